package org.facefit.ui.teach;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;

/** Stage 7, the textured model (paper §4.3, Fig. 8c): the whole head drawn with the new UVs, front view. */
final class TexturedView implements StageView {
    @Override
    public void paint(StageScene s, Graphics2D g, BufferedImage img, Panels p) {
        s.texturedWhole(img, p.all(), s.data().positions(), s.data().uv());
        StageDraw.caption(g, p.width(), "textured model with the new UVs (front)", null);
    }
}
