package org.facefit.ui.view;

import java.lang.management.ManagementFactory;
import org.facefit.settings.Settings;

/**
 * Start-up milestones, printed to standard error in milliseconds since the JVM started when
 * {@code facefit.timing=true} (docs/benchmarks/ui.md measures start-up with them), each with the
 * process's CPU time so far (all threads, the JVM's own included): on a shared machine the wall time
 * of a start varies severalfold with the load, its CPU time much less.
 */
public final class StartupTiming {
    private StartupTiming() {
    }

    /** Prints "facefit: WHAT N ms after JVM start, cpu M ms" when timing is on. */
    public static void mark(String what) {
        if (!Settings.timing()) return;
        long ms = System.currentTimeMillis() - ManagementFactory.getRuntimeMXBean().getStartTime();
        System.err.println("facefit: " + what + " " + ms + " ms after JVM start, cpu " + cpuMillis() + " ms");
    }

    /** The process's CPU time in ms (user and system, every thread), or -1 where the JVM does not say. */
    static long cpuMillis() {
        if (ManagementFactory.getOperatingSystemMXBean() instanceof com.sun.management.OperatingSystemMXBean os) {
            long ns = os.getProcessCpuTime();
            return ns < 0 ? -1 : ns / 1_000_000;
        }
        return -1;
    }
}
