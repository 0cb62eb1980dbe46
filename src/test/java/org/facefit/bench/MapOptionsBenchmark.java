package org.facefit.bench;

import java.util.concurrent.TimeUnit;
import org.facefit.correspond.HeadLandmarks;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.project.MappingOptions;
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
 * The project's mapping options (docs/mapping.md): precompute and a texture-point remap of the default
 * project under each {@code mapping.parameterization}, with 0 or 2 interior point constraints (nose
 * tip prn and chin pg, 5 px off the plain mapping), moving a mouth contour point or the nose tip.
 * {@code ./bench MapOptionsBenchmark -f 1 -wi 3 -i 5 -w 1 -r 1}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class MapOptionsBenchmark {
    @Param({"0", "2"})
    public int levels;

    @Param({"mean-value", "shape-preserving", "uniform"})
    public String parameterization;

    @Param({"0", "2"})
    public int interior;

    private MappingSession session;
    private int mouthId, noseId;
    private double mx, my, nx, ny;
    private boolean flip;

    @Setup(Level.Trial)
    public void setUp() {
        Mesh mesh = Subdivision.loop(EmbeddedData.genericHead(), levels);
        Project p = Project.defaultProject();
        p.setMapping(new MappingOptions(parameterization, p.mapping().region(), true));
        HeadLandmarks lm = HeadLandmarks.embedded();
        if (interior > 0) {
            MappingSession plain = new MappingSession(Project.defaultProject(), Subdivision.loop(EmbeddedData.genericHead(), levels), 512, 512);
            double[] uv = plain.solve();
            String[] names = {"prn", "pg"};
            for (int k = 0; k < interior; k++) {
                int v = lm.vertex(names[k]);
                int id = p.correspondences().add(SurfacePoint.ofVertex(v), new TexturePoint(uv[2 * v] * 512 + 3, (1 - uv[2 * v + 1]) * 512 - 4), names[k]).id();
                if (k == 0) noseId = id;
            }
        }
        session = new MappingSession(p, mesh, 512, 512);
        session.solve();
        int border = p.contour(org.facefit.correspond.FeatureContour.Name.FACE_BORDER).orElseThrow().size();
        mouthId = session.controlIds()[border + 3];
        mx = p.correspondences().byId(mouthId).texture().x();
        my = p.correspondences().byId(mouthId).texture().y();
        if (interior > 0) {
            nx = p.correspondences().byId(noseId).texture().x();
            ny = p.correspondences().byId(noseId).texture().y();
        }
    }

    @Benchmark
    public Object precompute() {
        session.precompute();
        return session;
    }

    /** A mouth contour point: M[:,k]·Δ plus, with interior constraints, their rank-one correction. */
    @Benchmark
    public Object moveMouthPoint() {
        flip = !flip;
        session.moveTexturePoint(mouthId, mx + (flip ? 0.5 : 0), my);
        return session;
    }

    /** The nose tip (interior constraint): K[:,c]·Δ; without constraints the same mouth move. */
    @Benchmark
    public Object moveNoseTip() {
        flip = !flip;
        if (interior == 0) session.moveTexturePoint(mouthId, mx + (flip ? 0.5 : 0), my);
        else session.moveTexturePoint(noseId, nx + (flip ? 0.5 : 0), ny);
        return session;
    }
}
