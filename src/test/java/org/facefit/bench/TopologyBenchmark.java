package org.facefit.bench;

import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.mesh.MeshValidation;
import org.facefit.mesh.RayMeshIntersector;
import org.facefit.mesh.Subdivision;
import org.facefit.mesh.ValidationReport;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

/**
 * Mesh core costs on the embedded head (6,388 triangles) and on its 4-level Loop subdivision
 * (1,635,328 triangles): topology build, validation, Loop subdivision, BVH build and ray queries.
 * Figures: docs/benchmarks/core.md.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class TopologyBenchmark {
    Mesh head, fine;
    MeshTopology headTopo, fineTopo;
    RayMeshIntersector headBvh;

    @Setup
    public void setUp() {
        head = EmbeddedData.genericHead();
        fine = Subdivision.loop(head, 4);
        headTopo = MeshTopology.of(head);
        fineTopo = MeshTopology.of(fine);
        headBvh = RayMeshIntersector.precompute(head);
    }

    @Benchmark
    public MeshTopology topologyHead() {
        return MeshTopology.of(head);
    }

    @Benchmark
    public MeshTopology topologyHead1_6M() {
        return MeshTopology.of(fine);
    }

    @Benchmark
    public ValidationReport validateHead() {
        return MeshValidation.validate(head, headTopo, MeshValidation.DEFAULT_RELATIVE_AREA_TOLERANCE);
    }

    @Benchmark
    public ValidationReport validateHead1_6M() {
        return MeshValidation.validate(fine, fineTopo, MeshValidation.DEFAULT_RELATIVE_AREA_TOLERANCE);
    }

    @Benchmark
    public Mesh loopHead1Level() {
        return Subdivision.loop(head, 1);
    }

    @Benchmark
    public Mesh loopHead4LevelsTo1_6M() {
        return Subdivision.loop(head, 4);
    }

    @Benchmark
    public RayMeshIntersector bvhBuildHead() {
        return RayMeshIntersector.precompute(head);
    }

    /** One pick: a ray from the front through the face. */
    @Benchmark
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public RayMeshIntersector.Hit rayHitHead() {
        return headBvh.closestHit(0.05, 7.3, 10, 0, 0, -1);
    }
}
