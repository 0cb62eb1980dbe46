package org.facefit.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.param.BarycentricMapper;
import org.facefit.param.BoundaryMapping;
import org.facefit.param.ContourInterpolation;
import org.facefit.param.MeshRegion;
import org.facefit.param.Parameterizer;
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
 * Flattening and texture mapping of the embedded head's face region (in front of mid-depth, above
 * the chin), midpoint-subdivided {@code level} times: head 3.3k / 12.9k / 51k / 205k vertices.
 * NATURAL ordering is only sane up to level 1 (select with -p); see docs/benchmarks/param.md.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class ParamBenchmark {
    @Param({"0", "1", "2"})
    public int level;

    @Param({"MINIMUM_DEGREE", "NESTED_DISSECTION", "REVERSE_CUTHILL_MCKEE"})
    public String ordering;

    static final double DRAG_TOLERANCE = 1e-6;

    private Mesh mesh;
    private MeshRegion face;
    private int[] outer;
    private double[] circle;
    private Parameterizer parameterizer;
    private double[] uv;
    private BarycentricMapper mapper;
    private double[] controls;
    private double[] texUV;
    private double[] bumped;
    private boolean toggle;
    private int moved;

    @Setup(Level.Trial)
    public void setUp() {
        mesh = Subdivision.midpoint(EmbeddedData.genericHead(), level);
        double[] p = mesh.positions();
        double minz = Double.POSITIVE_INFINITY, maxz = Double.NEGATIVE_INFINITY;
        for (int v = 0; v < mesh.vertexCount(); v++) { minz = Math.min(minz, p[3 * v + 2]); maxz = Math.max(maxz, p[3 * v + 2]); }
        double z0 = (minz + maxz) / 2;
        List<Integer> ts = new ArrayList<>();
        for (int t = 0; t < mesh.triangleCount(); t++) {
            boolean in = true;
            for (int c = 0; c < 3; c++) in &= p[3 * mesh.vertex(t, c) + 2] > z0 && p[3 * mesh.vertex(t, c) + 1] > 6.5;
            if (in) ts.add(t);
        }
        face = MeshRegion.of(mesh, ts.stream().mapToInt(Integer::intValue).toArray());
        outer = face.outerLoop(p);
        circle = BoundaryMapping.toCircle(p, outer, 0.5, 0.5, 0.5);
        // drag-loop tolerance: relative residual 1e-6 is far below a pixel even on a 4096² texture
        parameterizer = new Parameterizer(Parameterizer.OrderingKind.valueOf(ordering)).tolerance(DRAG_TOLERANCE);
        parameterizer.precompute(p, face, outer);
        uv = new double[2 * mesh.vertexCount()];
        parameterizer.solve(circle, uv);
        List<int[]> loops = new ArrayList<>();
        loops.add(outer);
        for (int[] l : face.boundaryLoops()) if (l != outer) loops.add(l);
        List<int[]> ctl = new ArrayList<>();
        for (int[] l : loops) {
            int step = Math.max(1, l.length / 16);
            int[] idx = new int[(l.length + step - 1) / step];
            for (int k = 0; k < idx.length; k++) idx[k] = step * k;
            ctl.add(idx);
        }
        ContourInterpolation interp = ContourInterpolation.chordLength(p, loops, ctl);
        mapper = BarycentricMapper.precompute(uv, face, loops, interp);
        controls = new double[2 * interp.controlCount()];
        int k = 0;
        for (int l = 0; l < loops.size(); l++) for (int i : ctl.get(l)) {
            int v = loops.get(l)[i];
            controls[2 * k] = 0.5 + 0.4 * p[3 * v];
            controls[2 * k + 1] = 0.5 + 0.4 * (p[3 * v + 1] - 7.2);
            k++;
        }
        texUV = new double[2 * mesh.vertexCount()];
        mapper.map(controls, texUV);
        bumped = p.clone();
        for (int v = 0; v < mesh.vertexCount(); v++) {
            double dx = p[3 * v] - 0.4, dy = p[3 * v + 1] - 7.0;
            bumped[3 * v + 2] += 0.03 * Math.exp(-(dx * dx + dy * dy) / 0.05);
        }
        System.out.printf("%n[param] level %d: head %d vertices, face region %d vertices, %d unknowns, LU fill %d, %d controls%n",
                level, mesh.vertexCount(), face.vertices().length, parameterizer.unknownCount(), parameterizer.factorNonZeros(), interp.controlCount());
    }

    /** Weights, ordering and LU factorization. */
    @Benchmark
    public Parameterizer precompute() {
        Parameterizer p = new Parameterizer(Parameterizer.OrderingKind.valueOf(ordering));
        p.precompute(mesh.positions(), face, outer);
        return p;
    }

    /** New boundary positions: two back-substitutions (u and v). */
    @Benchmark
    public double[] solve() {
        parameterizer.solve(circle, uv);
        return uv;
    }

    /** One texture point moved: rank-one update of every UV (BarycentricMapper.moveControl). */
    @Benchmark
    public double[] remapOnePoint() {
        moved = (moved + 1) % (controls.length / 2);
        double d = toggle ? 1e-3 : -1e-3;
        toggle = !toggle;
        mapper.moveControl(moved, controls[2 * moved] + d, controls[2 * moved + 1], texUV);
        return texUV;
    }

    /** All texture points: UV = M · T. */
    @Benchmark
    public double[] remapAll() {
        mapper.map(controls, texUV);
        return texUV;
    }

    /** Drag step: deform (alternating between two shapes), re-weight changed rows, iterative re-flatten. */
    @Benchmark
    public double[] dragStep() {
        toggle = !toggle;
        parameterizer.updateGeometry(toggle ? bumped : mesh.positions());
        parameterizer.solve(circle, uv);
        return uv;
    }
}
