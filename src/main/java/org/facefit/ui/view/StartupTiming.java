package org.facefit.ui.view;

import java.lang.management.ManagementFactory;
import org.facefit.settings.Settings;

/**
 * Start-up milestones, printed to standard error in milliseconds since the JVM started when
 * {@code facefit.timing=true} (docs/benchmarks/ui.md measures start-up with them).
 */
public final class StartupTiming {
    private StartupTiming() {
    }

    /** Prints "facefit: WHAT N ms after JVM start" when timing is on. */
    public static void mark(String what) {
        if (!Settings.timing()) return;
        long ms = System.currentTimeMillis() - ManagementFactory.getRuntimeMXBean().getStartTime();
        System.err.println("facefit: " + what + " " + ms + " ms after JVM start");
    }
}
