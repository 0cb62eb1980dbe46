package org.facefit.ui.teach;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;

import org.facefit.teach.TeachData;

/** Stage 6, UVs over the texture: the region's UV mesh drawn on the photo, with the feature points. */
final class UvsView implements StageView {
    @Override
    public void paint(StageScene s, Graphics2D g, BufferedImage img, Panels p) {
        uvMesh(s, StageDraw.clip(g, p.all()), p.all());
        StageDraw.caption(g, p.width(), "UV mesh of the face over the texture", null);
    }

    private static void uvMesh(StageScene s, Graphics2D g, Rectangle r) {
        TeachData d = s.data();
        View2D v = s.drawTexture(g, r);
        int w = d.texture().width, h = d.texture().height;
        double[] uv = d.uv();
        int[] tri = d.triangles();
        g.setColor(new Color(255, 255, 255, 150));
        g.setStroke(new BasicStroke(1f));
        Path2D p = new Path2D.Float(Path2D.WIND_NON_ZERO, 4 * d.regionTriangles().length);
        for (int f : d.regionTriangles()) {
            for (int c = 0; c < 3; c++) {
                int vi = tri[3 * f + c];
                double x = v.sx(uv[2 * vi] * w), y = v.sy((1 - uv[2 * vi + 1]) * h);
                if (c == 0) p.moveTo(x, y); else p.lineTo(x, y);
            }
            p.closePath();
        }
        StageDraw.drawFast(g, p);
        for (TeachData.Feature f : d.features()) StageDraw.dot(g, v.sx(f.texX()), v.sy(f.texY()), 5, StageDraw.FEATURE, null);
    }
}
