package org.facefit.render;

/**
 * A marker drawn as a screen-size disc at a model-space point.
 *
 * @param rgb   colour 0xRRGGBB
 * @param label a non-negative index drawn beside the disc, or {@link #NO_LABEL}
 */
public record OverlayPoint(double x, double y, double z, int rgb, int label) {
    public static final int NO_LABEL = -1;

    public OverlayPoint(double x, double y, double z, int rgb) {
        this(x, y, z, rgb, NO_LABEL);
    }
}
