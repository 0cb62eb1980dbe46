package org.facefit.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.FaceSpaceIO;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.PcaBuilder;
import org.facefit.facespace.PopulationSampler;
import org.facefit.facespace.ReferenceModel;
import org.facefit.facespace.TargetLibrary;
import org.facefit.settings.Settings;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;

/**
 * The face space of the 3k head from the default population (200 faces): build, load (a file, and
 * the default space from the user cache, in a temporary cache folder), project.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class FaceSpaceBenchmark {
    ReferenceModel ref;
    List<double[]> faces;
    FaceSpace space;
    Path file;
    Path cache;
    double[] face;

    @Setup
    public void setup() throws IOException {
        ref = ReferenceModel.embedded();
        faces = new PopulationSampler(TargetLibrary.embedded(),
                ref.mesh().positions()).sampleAligned(PopulationSampler.Config.defaults(), ref);
        space = FaceSpace.build(faces, ref, PcaBuilder.DEFAULT_KEEP);
        file = Files.createTempFile("facefit-bench", ".fs");
        FaceSpaceIO.write(space, file);
        face = space.sample(7);
        cache = Files.createTempDirectory("facefit-bench-cache");
        System.setProperty(Settings.CACHE_DIR, cache.toString());
        FaceSpaceIO.write(space, FaceSpaces.defaultFile());
    }

    @TearDown
    public void tearDown() throws IOException {
        Files.deleteIfExists(file);
        Files.deleteIfExists(FaceSpaces.defaultFile());
        Files.deleteIfExists(FaceSpaces.defaultFile().getParent());
        Files.deleteIfExists(cache);
        System.clearProperty(Settings.CACHE_DIR);
    }

    /** Global and eight regional PCA spaces from 200 faces (sampling excluded). */
    @Benchmark
    public FaceSpace build() {
        return FaceSpace.build(faces, ref, PcaBuilder.DEFAULT_KEEP);
    }

    /** Reading the 3.2 MB face-space file. */
    @Benchmark
    public FaceSpace load() throws IOException {
        return FaceSpaceIO.read(file);
    }

    /** The default space as a new process gets it: version key (CRC of the bundled inputs), cache file read. */
    @Benchmark
    public FaceSpace loadDefault() {
        return FaceSpaces.loadDefault();
    }

    /** Coefficients of one face in the global space. */
    @Benchmark
    public double[] projectGlobal() {
        return space.global().project(face);
    }
}
