package org.facefit.bench;

import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.mesh.Subdivision;
import org.facefit.param.untangle.Untangler;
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
 * The untangle stage ({@link Untangler}, Garanzha et al. 2021) of the default project's linear map on
 * the generic head, Loop-subdivided {@code levels} times (3,260 → 51.4k vertices): adjacency + the
 * whole ε schedule from the linear UVs (what {@code MappingSession.solve()}, {@code endDrag()} and
 * {@code settle()} add to the linear map), pins as in the session (controls, contours, mesh boundary).
 * {@code untangle}: cold, projected Newton (the default); {@code untangleLbfgs}: cold, the first
 * version (L-BFGS); {@code warm}: after a 1.8 px texture-point move, from the previous result carried by
 * the linear change. One command: {@code java -cp … org.openjdk.jmh.Main UntangleBenchmark -f 1 -wi 2 -i 3 -w 1 -r 1}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class UntangleBenchmark {
    @Param({"0", "2"})
    public int levels;

    private Mesh mesh;
    private double[] linear;
    private boolean[] pinned;
    private double[] warmGuess;

    @Setup(Level.Trial)
    public void setUp() {
        mesh = Subdivision.loop(EmbeddedData.genericHead(), levels);
        MappingSession s = new MappingSession(Project.defaultProject(), mesh, 512, 512).untangle(false);
        s.solve();
        linear = s.linearUvs();
        MappingSnapshot snap = s.snapshot();
        pinned = new boolean[mesh.vertexCount()];
        for (int v : snap.featureVertices()) pinned[v] = true;
        for (MappingSnapshot.Contour c : snap.contours()) for (int v : c.vertices()) pinned[v] = true;
        for (int[] loop : MeshTopology.of(mesh).boundaryLoops()) for (int v : loop) pinned[v] = true;
        // warm: the untangled map of this linear map, then texture point controlIds()[5] moved by
        // (1.5, −1) px (the new linear map from a fresh session): guess = L1 + (U0 − L0), as UntangleStage
        double[] u0 = linear.clone();
        Untangler.precompute(mesh.positions(), mesh.triangles(), pinned).solve(u0);
        Project p = Project.defaultProject();
        org.facefit.correspond.Correspondence c = p.correspondences().byId(s.controlIds()[5]);
        p.correspondences().moveTexturePoint(c.id(), new org.facefit.correspond.TexturePoint(c.texture().x() + 1.5, c.texture().y() - 1.0));
        MappingSession moved = new MappingSession(p, mesh.copy(), 512, 512).untangle(false);
        moved.solve();
        warmGuess = moved.linearUvs();
        for (int i = 0; i < warmGuess.length; i++) warmGuess[i] += u0[i] - linear[i];
    }

    /** A warm untangle after a small texture-point move (what {@code settle()} does on release). */
    @Benchmark
    public Untangler.Result warm() {
        double[] uv = warmGuess.clone();
        return Untangler.precompute(mesh.positions(), mesh.triangles(), pinned).solve(uv);
    }

    /** The first version's settings (L-BFGS), cold, for comparison. */
    @Benchmark
    public Untangler.Result untangleLbfgs() {
        double[] uv = linear.clone();
        return Untangler.precompute(mesh.positions(), mesh.triangles(), pinned).solve(uv, Untangler.LBFGS);
    }

    @Benchmark
    public Untangler.Result untangle() {
        double[] uv = linear.clone();
        return Untangler.precompute(mesh.positions(), mesh.triangles(), pinned).solve(uv);
    }
}
