package org.facefit.bench;

import java.util.concurrent.TimeUnit;
import org.facefit.param.BarycentricMapper;
import org.facefit.param.ContourInterpolation;
import org.facefit.param.LocalReflattener;
import org.facefit.param.MouthDrag;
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
 * Windowed re-flatten during a mouth drag ({@link MouthDrag}: vertices within 1.5 cm of the mouth
 * loop move) on the head midpoint-subdivided {@code level} times (3.3k / 12.9k / 51k / 205k vertices).
 * The window margin is {@code DEFAULT_MARGIN << level} rings (the same physical width at every level).
 * A drag step alternates between 45 % and 50 % of a strong drag, the window factored at rest.
 * See docs/benchmarks/reflatten.md.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class ReflattenBenchmark {
    @Param({"0", "1", "2"})
    public int level;

    @Param({"ITERATE", "REFACTOR"})
    public String mode;

    /** Margin in rings at head resolution (scaled by 2^level); -1: LocalReflattener.DEFAULT_MARGIN. */
    @Param({"-1"})
    public int margin;

    private MouthDrag drag;
    private Parameterizer par;
    private LocalReflattener local;
    private BarycentricMapper mapper;
    private double[] flat, texUV, a, b;
    private int[] window;
    private int rings;
    private boolean toggle;

    @Setup(Level.Trial)
    public void setUp() {
        drag = new MouthDrag(level);
        par = new Parameterizer();
        par.precompute(drag.mesh.positions(), drag.face, drag.outer);
        flat = new double[2 * drag.mesh.vertexCount()];
        par.solve(drag.circle, flat);
        ContourInterpolation interp = ContourInterpolation.chordLength(drag.mesh.positions(), drag.loops, drag.controlsOnLoops);
        mapper = BarycentricMapper.precompute(flat, drag.face, drag.loops, interp);
        texUV = new double[flat.length];
        mapper.map(drag.texturePoints(), texUV);
        rings = (margin < 0 ? LocalReflattener.DEFAULT_MARGIN : margin) << level;
        local = new LocalReflattener(par).mode(LocalReflattener.Mode.valueOf(mode));
        local.precompute(drag.moved, rings);
        window = local.windowVertices();
        a = drag.deform(0.45);
        b = drag.deform(0.5);
        local.solve(a, drag.circle, flat);
        System.out.printf("%n[reflatten] level %d: head %d V, face %d V, moved %d, margin %d rings, window %d unknowns (of %d), window LU fill %d%n",
                level, drag.mesh.vertexCount(), drag.face.vertices().length, drag.moved.length, rings, local.windowUnknowns(),
                par.unknownCount(), local.factorNonZeros());
    }

    /** Drag start: window growth, pattern, minimum degree ordering and LU of the window. */
    @Benchmark
    public LocalReflattener dragStart() {
        LocalReflattener l = new LocalReflattener(par).mode(LocalReflattener.Mode.valueOf(mode));
        l.precompute(drag.moved, rings);
        return l;
    }

    /** Re-weight the changed rows and solve the window (fixed outer ring). */
    @Benchmark
    public double[] stepSolve() {
        toggle = !toggle;
        local.solve(toggle ? b : a, drag.circle, flat);
        return flat;
    }

    /** Whole drag step: re-flatten the window, new contour interpolation, M rows of the window, remap of the window. */
    @Benchmark
    public double[] dragStep() {
        toggle = !toggle;
        double[] p = toggle ? b : a;
        local.solve(p, drag.circle, flat);
        ContourInterpolation interp = ContourInterpolation.chordLength(p, drag.loops, drag.controlsOnLoops);
        mapper.updateRows(window, flat, interp);
        mapper.mapRows(window, texUV);
        return texUV;
    }

    /** M rows of the window and remap of the window only. */
    @Benchmark
    public double[] stepRemap() {
        mapper.updateRows(window, flat);
        mapper.mapRows(window, texUV);
        return texUV;
    }
}
