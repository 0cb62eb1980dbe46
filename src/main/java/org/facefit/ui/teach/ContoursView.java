package org.facefit.ui.teach;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;

/** Stage 2, contour interpolation (paper §4.3): shortest edge paths on the mesh, arc-length points on the texture. */
final class ContoursView implements StageView {
    @Override
    public void paint(StageScene s, Graphics2D g, BufferedImage img, Panels p) {
        FeaturePanels.mesh(s, g, img, p.left(), true);
        FeaturePanels.texture(s, StageDraw.clip(g, p.right()), p.right(), true);
        StageDraw.caption(g, p.width(), "mesh contour paths", "texture contour points by arc length");
    }
}
