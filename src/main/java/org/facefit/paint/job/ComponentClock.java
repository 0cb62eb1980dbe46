package org.facefit.paint.job;

import org.facefit.paint.AnalogyMonitor;

/**
 * Passes progress and cancellation through and times each component of a {@link org.facefit.paint.ComponentPainter}
 * run from the progress it reports: component k reports done ∈ [k·T, (k+1)·T) of n·T, T its own pixel count, so a
 * component's time runs from its first report to the next component's first report (the last one's to the end).
 */
final class ComponentClock implements AnalogyMonitor {
    private final AnalogyMonitor inner;
    private final long[] first;
    private final long start = System.nanoTime();
    private long last = start;

    ComponentClock(AnalogyMonitor inner, int components) {
        this.inner = inner;
        this.first = new long[components];
    }

    @Override
    public void progress(long done, long total) {
        long now = System.nanoTime();
        last = now;
        int n = first.length;
        long per = Math.max(1, total / n);
        int k = (int) Math.min(n - 1, done / per);
        if (done % per == 0 && done > 0 && k > 0 && done / per == k) k--;
        if (first[k] == 0) first[k] = k == 0 ? start : now;
        inner.progress(done, total);
    }

    @Override
    public boolean cancelled() {
        return inner.cancelled();
    }

    /** Milliseconds per component (0 for a component that never reported). */
    double[] millis() {
        int n = first.length;
        double[] ms = new double[n];
        for (int k = 0; k < n; k++) {
            if (first[k] == 0) continue;
            long end = last;
            for (int j = k + 1; j < n; j++) {
                if (first[j] != 0) {
                    end = first[j];
                    break;
                }
            }
            ms[k] = (end - first[k]) / 1e6;
        }
        return ms;
    }
}
