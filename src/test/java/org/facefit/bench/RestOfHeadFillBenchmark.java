package org.facefit.bench;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.project.Project;
import org.facefit.texture.RestOfHeadFill;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

/**
 * {@link RestOfHeadFill#prepare} on the default project (512² portrait) after the mapping settled:
 * {@code level} 0 = the embedded 3k head, 1 = Loop-subdivided once (13k).
 * Run: {@code java -cp ... org.openjdk.jmh.Main RestOfHeadFillBenchmark -f 1 -wi 3 -i 5 -w 1 -r 1}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class RestOfHeadFillBenchmark {
    @Param({"0", "1"})
    public int level;

    private InterleavedU8 photo;
    private Mesh mesh;
    private MappingSnapshot snap;

    @Setup
    public void setup() throws IOException {
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        }
        mesh = level == 0 ? EmbeddedData.genericHead() : Subdivision.loop(EmbeddedData.genericHead(), level);
        MappingSession s = new MappingSession(Project.defaultProject(), mesh, photo.width, photo.height);
        s.solve();
        snap = s.snapshot();
    }

    @Benchmark
    public InterleavedU8 prepare() {
        return RestOfHeadFill.prepare(photo, mesh, snap, RestOfHeadFill.Config.DEFAULT).texture();
    }
}
