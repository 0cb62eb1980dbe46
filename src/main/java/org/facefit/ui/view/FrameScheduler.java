package org.facefit.ui.view;

import java.awt.EventQueue;
import org.facefit.settings.Settings;

/**
 * When and how fast a {@link GLView} draws: interactions (a drag of the camera or of an editor's
 * curve) switch it into interactive frames, and frame requests made while one is pending collapse into
 * it. All methods are for the event thread.
 *
 * <p>A requested frame is an ordinary event, unlike {@code repaint()} (a low-priority paint event
 * that a stream of mouse drags starves), so it takes turns with the mouse: the view shows the newest
 * state at the rate it can draw, however often mouse moves and finished drag steps ask. While
 * interacting the view turns its repaint requests into frame requests too.
 */
public final class FrameScheduler {
    private final Runnable drawNow;
    private final Runnable repaint;
    private boolean interactive;
    private boolean frameRequested;
    private double interactiveScale = Double.NaN;

    /** {@code drawNow} draws a frame on the calling thread; {@code repaint} asks for an ordinary repaint. */
    FrameScheduler(Runnable drawNow, Runnable repaint) {
        this.drawNow = drawNow;
        this.repaint = repaint;
    }

    /**
     * Draws soon, once, on the event thread: requests made before the frame is drawn collapse into it.
     */
    public void requestFrame() {
        if (frameRequested) return;
        frameRequested = true;
        EventQueue.invokeLater(this::requestedFrame);
    }

    private void requestedFrame() {
        frameRequested = false;
        drawNow.run();
    }

    /**
     * Marks the start or end of an interaction (a drag): frames are drawn fast (no multisampling,
     * reduced resolution) until it ends; the end redraws at full quality.
     */
    public void setInteractive(boolean on) {
        if (interactive == on) return;
        interactive = on;
        if (!on) repaint.run();
    }

    public boolean isInteractive() { return interactive; }

    /**
     * Whether a repaint request becomes a {@link #requestFrame}: while interacting, on the event thread.
     * As a separate paint event it would draw the same state a second time whenever the queue emptied.
     */
    boolean collapsesRepaints() {
        return interactive && EventQueue.isDispatchThread();
    }

    /** Overrides the interactive resolution fraction (0.1..1; NaN: the default), for measurements. */
    public void setInteractiveScale(double s) {
        interactiveScale = Double.isNaN(s) ? s : Math.max(0.1, Math.min(1, s));
    }

    /**
     * Fraction of the resolution drawn while interacting: the surface is drawn at it and magnified,
     * without multisampling (on a software renderer, llvmpipe, 4× MSAA costs 2–3× per frame); frames at
     * rest are full resolution and multisampled. ½ unless {@code facefit.interactiveScale} ({@link Settings})
     * or {@link #setInteractiveScale} says otherwise. Measured on the embedded 3k head
     * (docs/benchmarks/ui-edit.md): 36.0 / 34.4 frames per second of drag at ½ against 30.6 / 26.2 at
     * full resolution.
     */
    double interactiveScale() {
        return Double.isNaN(interactiveScale) ? Settings.interactiveScale() : interactiveScale;
    }
}
