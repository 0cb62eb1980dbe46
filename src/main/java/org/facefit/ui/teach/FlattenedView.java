package org.facefit.ui.teach;

import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;

import org.facefit.teach.TeachData;

/** Stage 3, the flattened region (paper §4.3; Floater 2003): the border on a circle, the interior by mean value weights. */
final class FlattenedView implements StageView {
    @Override
    public void paint(StageScene s, Graphics2D g, BufferedImage img, Panels p) {
        flat(s, g, p.all(), false);
        StageDraw.caption(g, p.width(), "flattened region: border on a circle, interior by mean value weights", null);
    }

    /** The flattened mesh, its border and the inner contours in r; with {@code chosen}, the chosen vertex too. */
    static void flat(StageScene s, Graphics2D g, Rectangle r, boolean chosen) {
        TeachData d = s.data();
        double[] f = s.flatDraw();
        View2D v = s.flatView(r);
        s.drawFlatMesh(g, v);
        TeachData.Contour b = d.border();
        g.setColor(StageDraw.BORDER);
        g.setStroke(new BasicStroke(2.5f));
        g.draw(StageDraw.loop2(v, f, b.vertices()));
        g.setColor(StageDraw.CONTOUR);
        g.setStroke(new BasicStroke(1.8f));
        for (TeachData.Contour c : d.contours()) if (c != b && s.inRegion(c)) g.draw(StageDraw.loop2(v, f, c.vertices()));
        if (chosen) {
            int vi = d.weights().vertex();
            StageDraw.dot(g, v.sx(f[2 * vi]), v.sy(f[2 * vi + 1]), 9, StageDraw.CHOSEN, null);
        }
    }
}
