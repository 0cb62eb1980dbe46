package org.facefit.facespace;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Supplier;
import java.util.zip.CRC32;
import org.facefit.data.EmbeddedData;
import org.facefit.files.UserCache;

/**
 * The default face space, out of the box: the two-level space ({@link FaceSpace}) of the built-in
 * MakeHuman population ({@link PopulationSampler.Config#defaults()}, {@link PcaBuilder#DEFAULT_KEEP})
 * on the embedded reference face. The space (3.2 MB) is not shipped in the jar; the first call on a
 * machine builds it (about 5 s) and writes it atomically into the user's cache folder
 * ({@link UserCache}) under a name that carries a version key; later calls and later runs read that
 * file (tens of milliseconds). The key changes with {@link #RECIPE}, the file format version, the
 * sampling configuration, the keep fraction and the bytes of the reference face, the head and the
 * modifier list, so a stale cache is never read. Bump {@link #RECIPE} when the population's code or
 * its bundled targets change.
 */
public final class FaceSpaces {
    /** Version of the recipe (the sampler's and the builder's code, the bundled targets). */
    public static final int RECIPE = 2;
    private static final String FOLDER = "facespace";
    private static FaceSpace memo;
    private static Path memoFile;

    private FaceSpaces() {
    }

    /**
     * The default face space, read or built once per process and cache folder (then shared: callers
     * must not change it).
     */
    public static synchronized FaceSpace defaultSpace() {
        Path file = defaultFile();
        if (memo == null || !file.equals(memoFile)) {
            memo = loadDefault();
            memoFile = file;
        }
        return memo;
    }

    /**
     * The default face space read from the cache, or built and cached when the cache has no valid
     * copy; an unwritable cache folder only costs the rebuild next time.
     *
     * @throws UncheckedIOException when the bundled data cannot be read (a broken installation)
     */
    public static FaceSpace loadDefault() {
        Path file = defaultFile();
        boolean cached = Files.isRegularFile(file);
        FaceSpace fs = loadOrBuild(file, FaceSpaces::buildDefault);
        if (!cached && Files.isRegularFile(file)) removeStale(file);
        return fs;
    }

    /** Deletes the default spaces of other keys beside {@code current} (older versions of FaceFit's). */
    private static void removeStale(Path current) {
        try (DirectoryStream<Path> old = Files.newDirectoryStream(current.getParent(), "default-*.fs")) {
            for (Path p : old) if (!p.equals(current)) Files.deleteIfExists(p);
        } catch (IOException e) {
            // stale copies only cost disk space
        }
    }

    /** Reads {@code file}, or builds with {@code builder} and writes the result there (atomically). */
    static FaceSpace loadOrBuild(Path file, Supplier<FaceSpace> builder) {
        if (Files.isRegularFile(file)) {
            try {
                return FaceSpaceIO.read(file);
            } catch (IOException e) {
                // a truncated or foreign file: rebuilt and replaced below
            }
        }
        FaceSpace fs = builder.get();
        try {
            FaceSpaceIO.write(fs, file);
        } catch (IOException e) {
            // the cache is only an optimisation
        }
        return fs;
    }

    /** Whether the cache holds the default space under the current key. */
    public static boolean isCached() {
        return Files.isRegularFile(defaultFile());
    }

    /** Where the default space is cached. */
    public static Path defaultFile() {
        return UserCache.folder().resolve(FOLDER).resolve("default-" + key() + ".fs");
    }

    /** Builds the default space from the bundled data (no cache). */
    public static FaceSpace buildDefault() {
        ReferenceModel ref = ReferenceModel.embedded();
        TargetLibrary lib;
        try {
            lib = TargetLibrary.embedded();
        } catch (IOException e) {
            throw new UncheckedIOException("bundled MakeHuman targets: " + e.getMessage(), e);
        }
        List<double[]> faces = new PopulationSampler(lib, ref.mesh().positions()).sampleAligned(PopulationSampler.Config.defaults(), ref);
        return FaceSpace.build(faces, ref, PcaBuilder.DEFAULT_KEEP);
    }

    /**
     * The version key: recipe, format, configuration and a CRC-32 of the bundled inputs. Built with
     * a StringBuilder, not the record's toString or String.format, whose first call in a process
     * costs about 100 ms of bootstrap.
     */
    static String key() {
        PopulationSampler.Config c = PopulationSampler.Config.defaults();
        StringBuilder recipe = new StringBuilder().append('r').append(RECIPE).append(" f").append(FaceSpaceIO.VERSION);
        for (double v : new double[] {c.count(), c.seed(), c.sigma(), c.asymmetry(), c.shapeChance(), c.shapeMax(), c.unitSigma(),
                PcaBuilder.DEFAULT_KEEP, RegionSupport.DEFAULT_BAND, RegionSupport.FOREHEAD_BAND}) {
            recipe.append(' ').append(v);
        }
        CRC32 crc = new CRC32();
        crc.update(recipe.toString().getBytes(StandardCharsets.UTF_8));
        for (String r : List.of(ReferenceModel.RESOURCE, EmbeddedData.HEAD_OBJ, TargetLibrary.EMBEDDED_DIR + TargetLibrary.MODIFIERS,
                PopulationSampler.MEANS_RESOURCE)) {
            try (InputStream in = EmbeddedData.open(r)) {
                crc.update(in.readAllBytes());
            } catch (IOException e) {
                throw new UncheckedIOException(r + ": " + e.getMessage(), e);
            }
        }
        String hex = Long.toHexString(crc.getValue());
        return new StringBuilder("r").append(RECIPE).append('-').append("00000000", hex.length(), 8).append(hex).toString();
    }
}
