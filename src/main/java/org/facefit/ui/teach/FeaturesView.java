package org.facefit.ui.teach;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;

/** Stage 1, feature points (paper §3.2, Fig. 3): the numbered points on the mesh and on the texture. */
final class FeaturesView implements StageView {
    @Override
    public void paint(StageScene s, Graphics2D g, BufferedImage img, Panels p) {
        FeaturePanels.mesh(s, g, img, p.left(), false);
        FeaturePanels.texture(s, StageDraw.clip(g, p.right()), p.right(), false);
        StageDraw.caption(g, p.width(), "mesh feature points (front view)", "texture feature points");
    }
}
