package org.facefit.render;

import static org.lwjgl.opengl.GL33C.glFinish;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Per-pass timing of frames, for measurements only: each {@link #mark} waits for the GL to finish
 * ({@code glFinish}) and adds the time since the previous mark to the named pass. The waits serialise
 * the pipeline, so a profiled frame is a little slower than an unprofiled one; the shares are what
 * counts. Used by {@link SceneRenderer} and the view when profiling is switched on; not thread-safe
 * (one drawing thread), {@link #snapshot} copies.
 */
public final class PassTimes {
    private final Map<String, long[]> passes = new LinkedHashMap<>();
    private long last;
    private int frames;

    /** Starts a frame: the next mark measures from here (after a glFinish, so earlier work is not counted). */
    public void begin() {
        glFinish();
        last = System.nanoTime();
        frames++;
    }

    /** Waits for the GL, then charges the time since the last mark to {@code pass}. */
    public void mark(String pass) {
        glFinish();
        markCpu(pass);
    }

    /** Charges the time since the last mark to {@code pass} without waiting for the GL (CPU-only work, e.g. a swap already done). */
    public void markCpu(String pass) {
        long now = System.nanoTime();
        long[] v = passes.computeIfAbsent(pass, k -> new long[2]);
        v[0] += now - last;
        v[1]++;
        last = now;
    }

    /** Frames begun since the last {@link #reset}. */
    public synchronized int frames() { return frames; }

    /** Mean milliseconds per frame of each pass (total time over frames begun), in first-seen order. */
    public synchronized Map<String, Double> meanMillisPerFrame() {
        Map<String, Double> out = new LinkedHashMap<>();
        for (Map.Entry<String, long[]> e : passes.entrySet()) out.put(e.getKey(), e.getValue()[0] / 1e6 / Math.max(1, frames));
        return out;
    }

    public synchronized void reset() {
        passes.clear();
        frames = 0;
    }

    /** "pass 1.23, pass 4.56 (total 5.79 ms over N frames)". */
    public synchronized String snapshot() {
        StringBuilder sb = new StringBuilder();
        double total = 0;
        for (Map.Entry<String, Double> e : meanMillisPerFrame().entrySet()) {
            if (sb.length() > 0) sb.append(", ");
            sb.append(e.getKey()).append(' ').append(String.format("%.2f", e.getValue()));
            total += e.getValue();
        }
        return sb + String.format(" (sum %.2f ms per frame over %d frames)", total, frames);
    }
}
