package org.facefit.tools;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.lang.management.ThreadMXBean;
import java.util.EnumMap;
import java.util.Locale;
import java.util.Map;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSession.Stage;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.project.Project;

/**
 * The default project's session precompute on the generic head Loop-subdivided LEVELS times, REPEAT
 * times in one JVM: wall and process CPU time of each, the heap in use after a collection, the peak
 * heap during the precompute (the sum of the heap pools' peaks from a collection before the run: an
 * upper bound, the pools peak at different moments), and per
 * stage the wall time, the calling thread's CPU time and the process's CPU time (all threads).
 * {@code java -cp target/facefit.jar src/test/java/org/facefit/tools/SessionPrecomputeTiming.java LEVELS REPEAT}
 */
public final class SessionPrecomputeTiming {
    private SessionPrecomputeTiming() {
    }

    public static void main(String[] args) {
        int levels = Integer.parseInt(args[0]), repeat = Integer.parseInt(args[1]);
        Mesh mesh = Subdivision.loop(EmbeddedData.genericHead(), levels);
        com.sun.management.OperatingSystemMXBean os =
                (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        for (int r = 0; r < repeat; r++) {
            System.gc(); // the previous run's session is garbage: not counted in this run's peak
            MappingSession s = new MappingSession(Project.defaultProject(), mesh, 512, 512);
            Map<Stage, long[]> cpu = new EnumMap<>(Stage.class);
            long[] last = new long[2];
            s.addListener(stage -> {
                long t = threads.getCurrentThreadCpuTime(), p = os.getProcessCpuTime();
                cpu.put(stage, new long[] {t - last[0], p - last[1]});
                last[0] = t;
                last[1] = p;
            });
            for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) pool.resetPeakUsage();
            long c0 = os.getProcessCpuTime(), t0 = System.nanoTime();
            last[0] = threads.getCurrentThreadCpuTime();
            last[1] = c0;
            s.precompute();
            long t1 = System.nanoTime(), c1 = os.getProcessCpuTime();
            long peak = 0;
            for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
                if (pool.getType() == MemoryType.HEAP) peak += pool.getPeakUsage().getUsed();
            }
            System.gc();
            long heap = ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed();
            System.out.printf(Locale.ROOT,
                    "level %d (%d vertices) run %d: precompute %.0f ms wall, %.0f ms CPU; heap after GC %.0f MB, peak ≤ %.0f MB%n",
                    levels, mesh.vertexCount(), r, (t1 - t0) / 1e6, (c1 - c0) / 1e6, heap / 1e6, peak / 1e6);
            Map<Stage, Long> wall = s.timingsNanos();
            for (Map.Entry<Stage, long[]> e : cpu.entrySet()) {
                System.out.printf(Locale.ROOT, "  %-17s %8.0f ms wall %8.0f ms thread CPU %8.0f ms process CPU%n",
                        e.getKey(), wall.getOrDefault(e.getKey(), 0L) / 1e6, e.getValue()[0] / 1e6, e.getValue()[1] / 1e6);
            }
        }
    }
}
