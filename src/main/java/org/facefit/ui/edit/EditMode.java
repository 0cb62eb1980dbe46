package org.facefit.ui.edit;

/** What a left click in the 3D view does. */
public enum EditMode {
    /** Orbit the camera (no editing). */
    VIEW("View"),
    /** Place, move and delete feature points and associate them with texture points. */
    POINTS("Points"),
    /** Select a template curve and drag its w, h (the {@link DepthModifier}, Ctrl by default) or L (Shift). */
    TEMPLATE("Template");

    private final String label;

    EditMode(String label) { this.label = label; }

    public String label() { return label; }
}
