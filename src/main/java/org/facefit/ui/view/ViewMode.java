package org.facefit.ui.view;

import org.facefit.render.SceneRenderer;

/** How the 3D view draws the head: lit grey surface, photo texture, or triangle edges only. */
public enum ViewMode {
    SHADED("Shaded"), TEXTURED("Textured"), WIREFRAME("Wireframe");

    private final String label;

    ViewMode(String label) {
        this.label = label;
    }

    public String label() {
        return label;
    }

    SceneRenderer.Mode renderMode() {
        return SceneRenderer.Mode.valueOf(name());
    }
}
