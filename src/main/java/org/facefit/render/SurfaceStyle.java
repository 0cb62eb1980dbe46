package org.facefit.render;

import java.util.Objects;

/** How {@link SceneRenderer} draws the surface: mode, wireframe overlay and colours. Mutable, one drawing thread. */
final class SurfaceStyle {
    SceneRenderer.Mode mode = SceneRenderer.Mode.SHADED;
    boolean wireframeOverlay;
    int surfaceColor = SceneRenderer.DEFAULT_SURFACE;
    int wireColor = SceneRenderer.DEFAULT_WIRE;
    float wireWidth = 1.0f;

    void setMode(SceneRenderer.Mode m) {
        mode = Objects.requireNonNull(m, "mode");
    }

    /** Wire colour (0xRRGGBB) and width in pixels, clamped to 0.5..8. */
    void setWire(int rgb, float widthPixels) {
        wireColor = rgb;
        wireWidth = Math.max(0.5f, Math.min(8f, widthPixels));
    }

    /** Whether triangle edges are drawn (alone or over the surface): the per-corner vertices are needed. */
    boolean wireframe() {
        return wireframeOverlay || mode == SceneRenderer.Mode.WIREFRAME;
    }
}
