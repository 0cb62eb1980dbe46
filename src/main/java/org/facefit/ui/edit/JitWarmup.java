package org.facefit.ui.edit;

import org.facefit.mapping.DragWarmup;
import org.facefit.settings.Settings;

/**
 * Once per process, when the first editor starts: a throwaway drag on a private session of the
 * embedded head ({@link DragWarmup}) on a low-priority daemon thread, so the first real drag does not
 * run while the JIT compiles its code. Stops at the first real drag. Property
 * {@code facefit.warmup=false} switches it off (measurements).
 */
final class JitWarmup {
    private static volatile boolean started, stop;

    private JitWarmup() { }

    /** Starts the warm-up unless it ran already or is switched off. Event thread. */
    static void startOnce() {
        if (started || !Settings.warmup()) return;
        started = true;
        Thread t = new Thread(() -> {
            try {
                DragWarmup.run(() -> stop);
            } catch (RuntimeException | LinkageError e) {
                // Only an optimisation: a failure changes nothing for the user.
            }
        }, "facefit-warmup");
        t.setDaemon(true);
        t.setPriority(Thread.MIN_PRIORITY);
        t.start();
    }

    /** A real drag begins: the warm-up stops between its steps. */
    static void stop() { stop = true; }
}
