package org.facefit.ui.teach;

import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;

/**
 * The picture of one stage of the stepper: paints the stage's panels and its caption line.
 * {@link StageViews} maps each stage to its view; {@link StagePainter} sets up the picture.
 */
interface StageView {
    /**
     * The panels below the caption line of a picture {@code width} pixels wide.
     *
     * @param left  the left half (mesh, flattened domain or before)
     * @param right the right half (texture or after)
     * @param all   both halves
     */
    record Panels(int width, Rectangle left, Rectangle right, Rectangle all) {}

    /** Paints the stage through {@code g} into {@code img} (the same image, for per-pixel layers). */
    void paint(StageScene scene, Graphics2D g, BufferedImage img, Panels p);
}
