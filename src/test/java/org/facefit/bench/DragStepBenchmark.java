package org.facefit.bench;

import java.util.EnumMap;
import java.util.Map;
import java.util.concurrent.TimeUnit;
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
import org.openjdk.jmh.annotations.TearDown;

/**
 * One mouth-template drag step of {@link MappingSession#setTemplateParameters} (deform by the
 * Laplacian applier, re-flatten the window around the mouth with {@code LocalReflattener}, rebuild
 * the rows of M that moved, remap them), alternating between two parameter vectors (L ±2 %, w ±0.002 dm)
 * as a drag would. The parts (the session's own System.nanoTime stage timings) are averaged over
 * the measured steps and printed at tear-down, with the first step of a drag (window built and
 * factored) and the first step of a second drag of the same template (window reused), both cold.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class DragStepBenchmark {
    @Param({"0", "1", "2", "3"})
    public int levels;

    @Param({"MINIMUM_DEGREE", "NATURAL"})
    public Parameterizer.OrderingKind ordering;

    private MappingSession session;
    private double[] a, b;
    private boolean flip;
    private final Map<MappingSession.Stage, Long> sums = new EnumMap<>(MappingSession.Stage.class);
    private long steps, rows;

    @Setup(Level.Trial)
    public void setUp() {
        if (ordering == Parameterizer.OrderingKind.NATURAL && levels >= 3) {
            throw new IllegalStateException("natural ordering at 208k vertices is skipped (LU fill gets silly)");
        }
        Mesh mesh = Subdivision.loop(EmbeddedData.genericHead(), levels);
        // the drag step does not untangle (endDrag does; UntangleBenchmark measures it): off, so set-up stays short
        session = new MappingSession(Project.defaultProject(), mesh, 512, 512).ordering(ordering).untangle(false);
        session.solve();
        session.fitTemplates();
        a = session.templateParameters(MappingSession.MOUTH);
        b = a.clone();
        b[0] *= 1.02;
        for (int i = 1; i < b.length; i++) b[i] += 0.002;
        // the first step of a drag builds and factors the re-flatten window: timed once here
        long t0 = System.nanoTime();
        session.setTemplateParameters(MappingSession.MOUTH, b);
        firstStepMs = (System.nanoTime() - t0) / 1e6;
        // a second drag of the same template reuses the window (MappingSession keeps it after endDrag)
        session.endDrag();
        t0 = System.nanoTime();
        session.setTemplateParameters(MappingSession.MOUTH, a);
        secondDragFirstStepMs = (System.nanoTime() - t0) / 1e6;
        flip = false;
    }

    private double firstStepMs, secondDragFirstStepMs;
    private int sweepStep;

    /** Steps per leg of {@link #dragSweep}: a to b in this many equal steps (0.2 % of L each), then back. */
    static final int SWEEP_LEG = 10;

    /** Step i of a triangle wave between a and b, {@link #SWEEP_LEG} steps per leg. */
    static double[] sweep(double[] a, double[] b, int i) {
        int k = i % (2 * SWEEP_LEG);
        double t = (double) (k <= SWEEP_LEG ? k : 2 * SWEEP_LEG - k) / SWEEP_LEG;
        double[] p = new double[a.length];
        for (int j = 0; j < a.length; j++) p[j] = a[j] + t * (b[j] - a[j]);
        return p;
    }

    /**
     * A drag as a mouse gives it: small steps in one direction (a → b in {@link #SWEEP_LEG} steps),
     * then back — unlike {@link #dragStep}'s jumps between two states, where the window solve's
     * start from the earlier steps' solutions finds the solution of two steps before.
     */
    @Benchmark
    public Object dragSweep() {
        session.setTemplateParameters(MappingSession.MOUTH, sweep(a, b, ++sweepStep));
        record();
        return session;
    }

    @Benchmark
    public Object dragStep() {
        flip = !flip;
        session.setTemplateParameters(MappingSession.MOUTH, flip ? b : a);
        record();
        return session;
    }

    private void record() {
        Map<MappingSession.Stage, Long> t = session.timingsNanos();
        for (MappingSession.Stage s : new MappingSession.Stage[] {MappingSession.Stage.DEFORM, MappingSession.Stage.REFLATTEN, MappingSession.Stage.FLAT_SOLVE, MappingSession.Stage.MAP_ROWS, MappingSession.Stage.REMAP, MappingSession.Stage.EXTEND, MappingSession.Stage.DRAG_STEP}) {
            sums.merge(s, t.getOrDefault(s, 0L), Long::sum);
        }
        steps++;
        rows += session.lastDragRowCount();
        var st = session.lastDragSolve();
        if (st != null) iterations += st.iterations();
    }

    private long iterations;

    @TearDown(Level.Trial)
    public void report() {

        StringBuilder sb = new StringBuilder("drag-step parts (mean ms over " + steps + " steps, levels=" + levels + ", " + ordering + "):");
        sb.append(String.format(" first_step(window factor, cold)=%.1f second_drag_first_step(window reused, cold)=%.1f", firstStepMs, secondDragFirstStepMs));
        sums.forEach((k, v) -> sb.append(' ').append(k.name().toLowerCase()).append('=').append(String.format("%.3f", v / 1e6 / steps)));
        sb.append(" rowsOfM=").append(steps == 0 ? 0 : rows / steps).append(" of ").append(session.regionTriangleCount()).append(" face triangles");
        sb.append(String.format(" windowIterations=%.2f", steps == 0 ? 0 : (double) iterations / steps));
        sb.append(" window=").append(session.lastDragWindowUnknowns()).append(" of ").append(session.flatteningUnknowns()).append(" unknowns");
        System.out.println(sb);
    }
}
