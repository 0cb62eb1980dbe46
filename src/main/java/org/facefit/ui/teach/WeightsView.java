package org.facefit.ui.teach;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.geom.Line2D;
import java.awt.image.BufferedImage;
import java.util.Locale;

import org.facefit.teach.TeachData;

/**
 * Stage 4, mean value weights (Floater 2003, Eq. 5.1): the flattened region with the chosen vertex,
 * and its one-ring zoomed: the angles α_j, the weights λ_ij as spoke widths, and the check that the
 * λ sum to 1 and reproduce the vertex.
 */
final class WeightsView implements StageView {
    @Override
    public void paint(StageScene s, Graphics2D g, BufferedImage img, Panels p) {
        FlattenedView.flat(s, g, p.left(), true);
        ring(s, g, p.right());
        StageDraw.caption(g, p.width(), "flattened region (click a vertex)",
                "one-ring of vertex " + s.data().weights().vertex() + ": λ_ij");
    }

    /** The one-ring of the chosen vertex, zoomed, in the flattened domain. */
    private static void ring(StageScene s, Graphics2D g, Rectangle r) {
        TeachData d = s.data();
        TeachData.VertexWeights w = d.weights();
        double[] f = s.flatDraw();
        int n = w.ring().length;
        double[] pts = new double[2 * (n + 1)];
        for (int j = 0; j < n; j++) { pts[2 * j] = f[2 * w.ring()[j]]; pts[2 * j + 1] = f[2 * w.ring()[j] + 1]; }
        pts[2 * n] = f[2 * w.vertex()];
        pts[2 * n + 1] = f[2 * w.vertex() + 1];
        Rectangle inner = new Rectangle(r.x, r.y, r.width, r.height - 70);
        View2D v = View2D.fit(pts, 2, inner, true, 60);
        double cx = v.sx(pts[2 * n]), cy = v.sy(pts[2 * n + 1]);
        g.setFont(g.getFont().deriveFont(Font.PLAIN, 12f));
        for (int j = 0; j < n; j++) {
            double x = v.sx(pts[2 * j]), y = v.sy(pts[2 * j + 1]);
            double x2 = v.sx(pts[2 * ((j + 1) % n)]), y2 = v.sy(pts[2 * ((j + 1) % n) + 1]);
            g.setColor(StageDraw.MESH.darker());
            g.setStroke(new BasicStroke(1.2f));
            g.draw(new Line2D.Double(x, y, x2, y2));
            g.setColor(StageDraw.CHOSEN);
            g.setStroke(new BasicStroke((float) (1 + 12 * w.lambda()[j])));
            g.draw(new Line2D.Double(cx, cy, x, y));
            // angle α_j label between spokes j and j+1 (3D angle, degrees)
            double mx = (x + x2) / 2 * 0.45 + cx * 0.55, my = (y + y2) / 2 * 0.45 + cy * 0.55;
            g.setColor(new Color(0x6A3FB0));
            g.drawString(String.format(Locale.ROOT, "α%d=%.0f°", j, Math.toDegrees(w.angles()[j])), (float) mx - 22, (float) my + 4);
        }
        for (int j = 0; j < n; j++) {
            double x = v.sx(pts[2 * j]), y = v.sy(pts[2 * j + 1]);
            StageDraw.dot(g, x, y, 7, StageDraw.BORDER, null);
            double dx = x - cx, dy = y - cy, len = Math.max(1, Math.hypot(dx, dy));
            g.setColor(StageDraw.TEXT);
            g.drawString(String.format(Locale.ROOT, "λ=%.3f", w.lambda()[j]),
                    (float) (x + 14 * dx / len) - 20, (float) (y + 14 * dy / len) + 4);
        }
        StageDraw.dot(g, cx, cy, 10, StageDraw.CHOSEN, null);
        double[] u = d.flatUV();
        double sum = 0, rx = 0, ry = 0;
        for (int j = 0; j < n; j++) {
            sum += w.lambda()[j];
            rx += w.lambda()[j] * u[2 * w.ring()[j]];
            ry += w.lambda()[j] * u[2 * w.ring()[j] + 1];
        }
        g.setColor(StageDraw.TEXT);
        g.setFont(g.getFont().deriveFont(Font.PLAIN, 13f));
        int ty = r.y + r.height - 48;
        g.drawString(String.format(Locale.ROOT, "Σλ = %.12f", sum), r.x + 16, ty);
        g.drawString(String.format(Locale.ROOT, "Σλ·u_j = (%.9f, %.9f)", rx, ry), r.x + 16, ty + 18);
        g.drawString(String.format(Locale.ROOT, "u_i      = (%.9f, %.9f)", u[2 * w.vertex()], u[2 * w.vertex() + 1]), r.x + 16, ty + 36);
    }
}
