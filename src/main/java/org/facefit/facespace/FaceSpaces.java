package org.facefit.facespace;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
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
    public static final int RECIPE = 1;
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
            memo = loadOrBuild(file, FaceSpaces::buildDefault);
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
        return loadOrBuild(defaultFile(), FaceSpaces::buildDefault);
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

    /** The version key: recipe, format, configuration and a CRC-32 of the bundled inputs. */
    static String key() {
        CRC32 crc = new CRC32();
        String recipe = "r" + RECIPE + " f" + FaceSpaceIO.VERSION + " " + PopulationSampler.Config.defaults() + " keep "
                + PcaBuilder.DEFAULT_KEEP;
        crc.update(recipe.getBytes(StandardCharsets.UTF_8));
        for (String r : List.of(ReferenceModel.RESOURCE, EmbeddedData.HEAD_OBJ, TargetLibrary.EMBEDDED_DIR + TargetLibrary.MODIFIERS)) {
            try (InputStream in = EmbeddedData.open(r)) {
                crc.update(in.readAllBytes());
            } catch (IOException e) {
                throw new UncheckedIOException(r + ": " + e.getMessage(), e);
            }
        }
        return String.format(Locale.ROOT, "r%d-%08x", RECIPE, crc.getValue());
    }
}
