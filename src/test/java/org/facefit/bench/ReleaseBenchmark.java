package org.facefit.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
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
import org.openjdk.jmh.annotations.TearDown;

/**
 * The release of a mouth-template drag on the default project, untangle on: {@link MappingSession#endDrag()}
 * (commit the re-flatten, rebuild M, remap, untangle, re-extend the rest of the head) until the shown map
 * is fold-free. Before each release one drag step (not timed) sets new mouth parameters, never repeating
 * (so the untangle stage's undo reuse does not apply): width × (1 + 0.03·sin(0.9·i)), height + 0.004·cos(0.7·i).
 * The thread CPU time per release is printed at tear-down (the machine is shared: wall time alone misleads).
 * {@code levels}: Loop subdivisions of the generic head (0: 3,260 vertices, 2: 51.4k).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class ReleaseBenchmark {
    @Param({"0", "2"})
    public int levels;

    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();
    private MappingSession session;
    private double[] fitted;
    private int step;
    private long cpuNanos, releases;

    @Setup(Level.Trial)
    public void setUp() {
        session = new MappingSession(Project.defaultProject(), Subdivision.loop(EmbeddedData.genericHead(), levels), 512, 512);
        session.solve();
        session.fitTemplates();
        fitted = session.templateParameters(MappingSession.MOUTH);
    }

    /** One drag step to parameters never used before (not timed). */
    @Setup(Level.Invocation)
    public void drag() {
        step++;
        double[] q = fitted.clone();
        q[0] *= 1 + 0.03 * Math.sin(0.9 * step);
        q[1] += 0.004 * Math.cos(0.7 * step);
        session.setTemplateParameters(MappingSession.MOUTH, q);
    }

    @Benchmark
    public Untangler.Result release() {
        long c0 = THREADS.getCurrentThreadCpuTime();
        session.endDrag();
        cpuNanos += THREADS.getCurrentThreadCpuTime() - c0;
        releases++;
        Untangler.Result r = session.untangleResult();
        if (r == null || !r.foldFree() || !session.isSettled()) throw new IllegalStateException("release left folds: " + r);
        return r;
    }

    @TearDown(Level.Trial)
    public void report() {
        System.out.printf("%nrelease at %d vertices: thread CPU %.1f ms per release over %d releases; last %s%n",
                session.linearUvs().length / 2, cpuNanos / 1e6 / Math.max(1, releases), releases,
                session.untangleResult());
    }
}
