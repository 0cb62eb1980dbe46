package org.facefit.ui.view;

import static org.lwjgl.opengl.GL33C.*;

import org.facefit.render.Camera;
import org.facefit.render.RenderTarget;
import org.facefit.render.SceneRenderer;

/**
 * How {@link GLView} draws one frame into the canvas's back buffer, and the offscreen targets it keeps
 * for that: at rest {@code restSamples}× multisampled offscreen and resolved (or straight into the canvas),
 * while interacting without multisampling, possibly at reduced resolution and magnified, the overlays
 * sharp on top. While the application starts ({@link #setStartFrames}) frames at rest go straight into
 * the canvas: on a software renderer (llvmpipe) the multisampled pass is the costliest part of the first
 * frame (docs/benchmarks/ui.md). GL thread only, with the view's context current.
 */
final class ViewFrames {
    /** Samples of the offscreen rest framebuffer (0: draw straight into the canvas). */
    private final int restSamples;
    /** While set, frames at rest are drawn straight into the canvas, without the multisampled offscreen pass. */
    private volatile boolean startFrames;
    private RenderTarget restTarget;
    private RenderTarget interactiveTarget;
    /** Changes whenever {@link #interactiveTarget} is made anew (the renderer keeps a surface per target). */
    private long interactiveSerial;

    ViewFrames(int restSamples) {
        this.restSamples = restSamples;
    }

    /** Plain frames at rest ({@code true}) or multisampled again; whether that ended the start frames (a redraw is due). */
    boolean setStartFrames(boolean on) {
        boolean was = startFrames;
        startFrames = on;
        return was && !on;
    }

    /**
     * Draws one frame of {@code w × h} framebuffer pixels; {@code fast} for an interactive frame, its surface
     * at {@code scale} of the resolution.
     */
    void draw(SceneRenderer renderer, Camera camera, int w, int h, boolean fast, double scale, ViewDiagnostics diagnostics) {
        renderer.setInteractiveLod(fast);
        if (fast) {
            int sw = Math.max(1, (int) Math.round(w * scale)), sh = Math.max(1, (int) Math.round(h * scale));
            // The surface offscreen (possibly at reduced resolution), copied or magnified into the canvas;
            // the overlays sharp on top at full resolution. The offscreen surface is kept: a frame in which
            // only the overlays changed (the curve following the mouse between drag steps) does not redraw it.
            RenderTarget before = interactiveTarget;
            interactiveTarget = sized(interactiveTarget, sw, sh, 0);
            if (interactiveTarget != before) interactiveSerial++;
            interactiveTarget.bind();
            if (!renderer.renderSurface(camera, sw, sh, interactiveSerial)) return;
            interactiveTarget.blitTo(0, w, h);
            diagnostics.mark(sw == w && sh == h ? "copy blit" : "magnify blit");
            // The canvas's depth format need not match the target's (no depth blit): depth-tested overlays
            // show through the surface until the interaction ends; the editor's are drawn on top anyway.
            glClearDepth(1.0);
            glClear(GL_DEPTH_BUFFER_BIT);
            renderer.renderOverlays(camera, w, h);
        } else if (restSamples > 0 && !startFrames) {
            restTarget = sized(restTarget, w, h, restSamples);
            restTarget.bind();
            renderer.render(camera, w, h);
            restTarget.blitTo(0, w, h);
            diagnostics.mark("MSAA resolve");
        } else {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            renderer.render(camera, w, h);
        }
    }

    private static RenderTarget sized(RenderTarget t, int w, int h, int samples) {
        if (t != null && t.width() == w && t.height() == h) return t;
        if (t != null) t.dispose();
        return new RenderTarget(w, h, samples);
    }

    /** Frees the offscreen targets (the context is about to go). */
    void dispose() {
        if (restTarget != null) restTarget.dispose();
        if (interactiveTarget != null) interactiveTarget.dispose();
        restTarget = interactiveTarget = null;
    }
}
