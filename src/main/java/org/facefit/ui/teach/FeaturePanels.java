package org.facefit.ui.teach;

import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;

import org.facefit.teach.TeachData;

/**
 * The two panels of the feature-point and contour stages (paper §3.2, §4.3): the mesh's front view
 * with the feature points (and the contour paths), the texture with its feature points (and the
 * contour points interpolated by arc length).
 */
final class FeaturePanels {
    private FeaturePanels() { }

    /** Front view of the face, faded, with the numbered feature points or the contour paths. */
    static void mesh(StageScene s, Graphics2D g, BufferedImage img, Rectangle r, boolean paths) {
        TeachData d = s.data();
        View2D v = s.frontView(r, d.positions(), s.faceVertices());
        s.textured(img, r, v, d.positions(), d.uv(), 0.55);
        if (paths) {
            for (TeachData.Contour c : d.contours()) {
                g.setColor(StageDraw.CONTOUR);
                g.setStroke(new BasicStroke(2f));
                g.draw(s.loop3(v, c.vertices(), true));
            }
        }
        int k = 0;
        for (TeachData.Feature f : d.features()) {
            StageDraw.dot(g, v.sx(f.x()), v.sy(f.y()), paths ? 5 : 7, StageDraw.FEATURE, paths ? null : Integer.toString(k++));
        }
    }

    /** The texture with the numbered feature points, or with the contour points and the feature points. */
    static void texture(StageScene s, Graphics2D g, Rectangle r, boolean contourPoints) {
        TeachData d = s.data();
        View2D v = s.drawTexture(g, r);
        if (contourPoints) {
            for (TeachData.Contour c : d.contours()) {
                double[] p = c.texturePx();
                g.setColor(StageDraw.CONTOUR);
                g.setStroke(new BasicStroke(1.2f));
                Path2D path = new Path2D.Double();
                for (int k = 0; k < c.size(); k++) {
                    if (k == 0) path.moveTo(v.sx(p[0]), v.sy(p[1])); else path.lineTo(v.sx(p[2 * k]), v.sy(p[2 * k + 1]));
                }
                path.closePath();
                g.draw(path);
                for (int k = 0; k < c.size(); k++) StageDraw.dot(g, v.sx(p[2 * k]), v.sy(p[2 * k + 1]), 3, StageDraw.CONTOUR, null);
            }
        }
        int k = 0;
        for (TeachData.Feature f : d.features()) {
            StageDraw.dot(g, v.sx(f.texX()), v.sy(f.texY()), contourPoints ? 5 : 7, StageDraw.FEATURE,
                    contourPoints ? null : Integer.toString(k++));
        }
    }
}
