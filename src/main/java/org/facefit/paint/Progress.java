package org.facefit.paint;

import java.util.EnumMap;

/**
 * Progress of a {@link FacePainter} run over all components: each component's analogy reports its own
 * done/total texels; this sums them, weighting a component not yet started by its target's size, and passes the
 * sum to the caller's monitor one call at a time. A heartbeat thread repeats the last figures every
 * {@value #HEARTBEAT_MS} ms, so that stages without reports of their own (loading the reference face, rasterising,
 * blending) still report well within a second.
 */
final class Progress implements AutoCloseable {
    /** Period of the heartbeat. */
    static final long HEARTBEAT_MS = 250;
    private final AnalogyMonitor monitor;
    private final java.util.concurrent.ScheduledExecutorService beat;
    private volatile boolean cancelled;
    private final EnumMap<FaceComponent, long[]> parts = new EnumMap<>(FaceComponent.class);

    Progress(AnalogyMonitor monitor) {
        this.monitor = monitor;
        beat = java.util.concurrent.Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "facefit-paint-progress");
            t.setDaemon(true);
            return t;
        });
        beat.scheduleAtFixedRate(this::heartbeat, HEARTBEAT_MS, HEARTBEAT_MS, java.util.concurrent.TimeUnit.MILLISECONDS);
    }

    private synchronized void heartbeat() {
        report();
        if (monitor.cancelled()) cancelled = true;
    }

    /** Stops the heartbeat. */
    @Override
    public void close() {
        beat.shutdownNow();
    }

    /** A component of this many target texels will run. */
    synchronized void expect(FaceComponent c, long texels) {
        parts.put(c, new long[] {0, Math.max(1, texels * 4 / 3)});
    }

    /** Reports between stages; throws when cancelled. */
    synchronized void stage() {
        report();
        if (cancelled || monitor.cancelled()) throw new AnalogyCancelledException();
    }

    private void report() {
        long done = 0, total = 0;
        for (long[] p : parts.values()) {
            done += p[0];
            total += p[1];
        }
        monitor.progress(done, Math.max(1, total));
    }

    /** The monitor one component's analogy reports to. */
    AnalogyMonitor part(FaceComponent c) {
        return new AnalogyMonitor() {
            @Override
            public void progress(long done, long total) {
                synchronized (Progress.this) {
                    long[] p = parts.get(c);
                    p[0] = done;
                    p[1] = Math.max(1, total);
                    report();
                }
            }

            @Override
            public boolean cancelled() {
                synchronized (Progress.this) {
                    return cancelled || monitor.cancelled();
                }
            }
        };
    }
}
