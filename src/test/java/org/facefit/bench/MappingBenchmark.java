package org.facefit.bench;

import java.util.concurrent.TimeUnit;
import org.facefit.correspond.Correspondence;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.param.Parameterizer;
import org.facefit.project.Project;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

/**
 * The mapping of the default project on the generic head, Loop-subdivided {@code levels} times
 * (3,260 → 13k → 52k → 208k vertices; the project's vertex ids keep their meaning): precompute
 * (contours, region, flattening + LU, linear map M, rest-of-head LU), solve (M·T + rest of head),
 * and a texture-point remap (rank-one update of the face UVs + rest-of-head back-substitution).
 * {@code ordering}: the flattening's fill-reducing ordering (NATURAL = none).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class MappingBenchmark {
    @Param({"0", "1", "2", "3"})
    public int levels;

    @Param({"MINIMUM_DEGREE", "NATURAL"})
    public Parameterizer.OrderingKind ordering;

    private Mesh mesh;
    private MappingSession session;
    private int id;
    private double x, y;
    private boolean flip;

    @Setup(Level.Trial)
    public void setUp() {
        if (ordering == Parameterizer.OrderingKind.NATURAL && levels >= 3) {
            throw new IllegalStateException("natural ordering at 208k vertices is skipped (LU fill gets silly)");
        }
        mesh = Subdivision.loop(EmbeddedData.genericHead(), levels);
        session = new MappingSession(Project.defaultProject(), mesh, 512, 512).ordering(ordering);
        session.solve();
        Correspondence c = session.project().correspondences().byId(session.controlIds()[3]);
        id = c.id();
        x = c.texture().x();
        y = c.texture().y();
    }

    @Benchmark
    public Object precompute() {
        session.precompute();
        return session;
    }

    @Benchmark
    public double[] solve() {
        return session.solve();
    }

    @Benchmark
    public Object textureRemap() {
        flip = !flip;
        session.moveTexturePoint(id, x + (flip ? 0.5 : 0), y);
        return session;
    }
}
