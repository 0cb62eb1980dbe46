package org.facefit.bench;

import java.util.concurrent.TimeUnit;
import org.facefit.correspond.ContourPath;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.HeadLandmarks;
import org.facefit.correspond.TextureContour;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.project.Project;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

/** Contour paths on the embedded head: what a drag of a feature point costs per frame. */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class ContourPathBenchmark {
    Mesh head;
    MeshTopology topo;
    int[] borderFeatures;
    int from, to;
    ContourPath border;

    @Setup
    public void setup() {
        head = EmbeddedData.genericHead();
        topo = MeshTopology.of(head);
        Project p = Project.defaultProject();
        borderFeatures = p.contour(FeatureContour.Name.FACE_BORDER).orElseThrow().resolve(p.correspondences())
                .stream().mapToInt(c -> c.mesh().vertex()).toArray();
        HeadLandmarks lm = HeadLandmarks.embedded();
        from = lm.vertex("ch_r");
        to = lm.vertex("ex_l");
        border = ContourPath.throughVertices(head, topo, borderFeatures, true);
    }

    /** One Dijkstra across the face (mouth corner to the far eye corner). */
    @Benchmark
    public int[] shortestPathAcrossTheFace() {
        return ContourPath.shortestPath(head, topo, from, to);
    }

    /** The whole face border of the default project (24 feature points, 24 Dijkstra runs). */
    @Benchmark
    public ContourPath faceBorderPath() {
        return ContourPath.throughVertices(head, topo, borderFeatures, true);
    }

    /** Arc-length weights of the face border's texture contour. */
    @Benchmark
    public TextureContour faceBorderWeights() {
        return TextureContour.of(border);
    }
}
