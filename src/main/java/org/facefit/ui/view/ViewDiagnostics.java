package org.facefit.ui.view;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Supplier;
import org.facefit.render.PassTimes;
import org.facefit.render.SceneRenderer;

/**
 * What tests and measuring tools read from a {@link GLView}: frames drawn, their durations, surfaces
 * drawn anew, per-pass timing, and a latch released by the first frame that showed a mesh. Obtained
 * with {@link GLView#diagnostics()}; the view writes it as it paints.
 */
public final class ViewDiagnostics {
    private final AtomicInteger paints = new AtomicInteger();
    private final CountDownLatch firstPaint = new CountDownLatch(1);
    private final Supplier<SceneRenderer> renderer;
    private volatile long lastFrameNanos;
    private volatile long lastPaintNanos;
    /** Per-pass frame timing while measuring, else null. */
    private PassTimes passTimes;

    ViewDiagnostics(Supplier<SceneRenderer> renderer) {
        this.renderer = renderer;
    }

    /** How many frames have been drawn. Any thread. */
    public int paintCount() { return paints.get(); }

    /** Released after the first frame that showed a mesh. */
    public CountDownLatch firstPaint() { return firstPaint; }

    /** Duration of the last whole paint (canvas lock, make current, paintGL, unlock), nanoseconds. */
    public long lastPaintNanos() { return lastPaintNanos; }

    /** Duration of the last paintGL (render + swap), nanoseconds. */
    public long lastFrameNanos() { return lastFrameNanos; }

    /** Frames so far that drew the surface anew (the others kept it and drew only the overlays). Event thread. */
    public int surfaceDrawCount() { return renderer.get().surfaceDraws(); }

    /** Makes the next frame draw its surface even if nothing changed (measurements of the drawing itself). Event thread. */
    public void redrawSurface() { renderer.get().redrawSurface(); }

    /**
     * Times every pass of the following frames into {@code t} (each pass then ends with a glFinish, so
     * frames get a little slower), or null to stop. Event thread.
     */
    public void setPassTimes(PassTimes t) {
        passTimes = t;
        renderer.get().setPassTimes(t);
    }

    /** Charges the time since the last mark to {@code pass}, while timing passes. */
    void mark(String pass) {
        if (passTimes != null) passTimes.mark(pass);
    }

    void beginFrame() {
        if (passTimes != null) passTimes.begin();
    }

    /** Counts a drawn frame of {@code nanos}; returns whether it is the first one (a mesh shown) to count. */
    boolean painted(long nanos, boolean meshShown) {
        lastFrameNanos = nanos;
        paints.incrementAndGet();
        if (meshShown && firstPaint.getCount() > 0) {
            firstPaint.countDown();
            return true;
        }
        return false;
    }

    void paintTook(long nanos) {
        lastPaintNanos = nanos;
    }
}
