package org.facefit.ui.teach;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.util.function.DoubleUnaryOperator;

import org.facefit.teach.TeachData;

/**
 * Stage 5, barycentric transfer (paper §4.3; Hormann–Floater 2006 for several loops): the chosen
 * vertex's mean value coordinates μ_p w.r.t. the flattened polygon, and the same μ_p on the texture
 * polygon, which give its texture coordinate.
 */
final class TransferView implements StageView {
    @Override
    public void paint(StageScene s, Graphics2D g, BufferedImage img, Panels p) {
        flatSide(s, g, p.left());
        textureSide(s, StageDraw.clip(g, p.right()), p.right());
        TeachData.Transfer tr = s.data().transfer();
        StageDraw.caption(g, p.width(), "μ_p of vertex " + tr.vertex() + " w.r.t. the flattened polygon",
                "same μ_p on the texture polygon");
    }

    private static void flatSide(StageScene s, Graphics2D g, Rectangle r) {
        View2D v = s.flatView(r);
        s.drawFlatMesh(g, v);
        TeachData.Transfer tr = s.data().transfer();
        double[] fp = tr.flatPolygon().clone();
        for (int p = 0; p < fp.length / 2; p++) { double[] q = s.disp(fp[2 * p], fp[2 * p + 1]); fp[2 * p] = q[0]; fp[2 * p + 1] = q[1]; }
        double[] pt = s.disp(tr.flatPoint()[0], tr.flatPoint()[1]);
        spokes(g, tr, fp, v::sx, v::sy, pt[0], pt[1]);
        polygons(g, tr, fp, v::sx, v::sy);
        StageDraw.dot(g, v.sx(pt[0]), v.sy(pt[1]), 8, StageDraw.CHOSEN, null);
    }

    private static void textureSide(StageScene s, Graphics2D g, Rectangle r) {
        TeachData d = s.data();
        View2D v = s.drawTexture(g, r);
        TeachData.Transfer tr = d.transfer();
        double[] tp = tr.texPolygon();
        int w = d.texture().width, h = d.texture().height;
        spokes(g, tr, tp, x -> v.sx(x * w), y -> v.sy((1 - y) * h), tr.uv()[0], tr.uv()[1]);
        polygons(g, tr, tp, x -> v.sx(x * w), y -> v.sy((1 - y) * h));
        StageDraw.dot(g, v.sx(tr.uv()[0] * w), v.sy((1 - tr.uv()[1]) * h), 8, StageDraw.CHOSEN, null);
    }

    /** Loops of the transfer polygon (border blue, holes green). */
    private static void polygons(Graphics2D g, TeachData.Transfer tr, double[] p, DoubleUnaryOperator sx, DoubleUnaryOperator sy) {
        int[] s = tr.loopStarts();
        for (int l = 0; l + 1 < s.length; l++) {
            Path2D path = new Path2D.Double();
            for (int k = s[l]; k < s[l + 1]; k++) {
                double x = sx.applyAsDouble(p[2 * k]), y = sy.applyAsDouble(p[2 * k + 1]);
                if (k == s[l]) path.moveTo(x, y); else path.lineTo(x, y);
            }
            path.closePath();
            g.setColor(l == 0 ? StageDraw.BORDER : StageDraw.CONTOUR);
            g.setStroke(new BasicStroke(2f));
            g.draw(path);
        }
    }

    /** Lines from the point to the polygon vertices, opacity by |μ_p| relative to the largest. */
    private static void spokes(Graphics2D g, TeachData.Transfer tr, double[] p, DoubleUnaryOperator sx, DoubleUnaryOperator sy,
                               double x, double y) {
        double max = 0;
        for (double m : tr.mu()) max = Math.max(max, Math.abs(m));
        g.setStroke(new BasicStroke(1f));
        for (int k = 0; k < tr.polygonSize(); k++) {
            int a = (int) Math.round(200 * Math.abs(tr.mu()[k]) / max) + 20;
            g.setColor(tr.mu()[k] >= 0 ? new Color(255, 140, 0, Math.min(255, a)) : new Color(120, 0, 200, Math.min(255, a)));
            g.draw(new Line2D.Double(sx.applyAsDouble(x), sy.applyAsDouble(y), sx.applyAsDouble(p[2 * k]), sy.applyAsDouble(p[2 * k + 1])));
        }
    }
}
