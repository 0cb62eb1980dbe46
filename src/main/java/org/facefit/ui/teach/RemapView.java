package org.facefit.ui.teach;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.facefit.teach.TeachData;

/**
 * Stage 9, drag and remap (texture mapping feedback, paper §4.5, Fig. 9b vs 9c): the dragged
 * feature before and after, zoomed, each textured with its own UVs and with its template curves.
 */
final class RemapView implements StageView {
    @Override
    public void paint(StageScene s, Graphics2D g, BufferedImage img, Panels p) {
        beforeAfter(s, g, img, p.left(), p.right());
        TeachData.Remap m = s.data().remap();
        StageDraw.caption(g, p.width(), caption(m, true), caption(m, false));
    }

    private static void beforeAfter(StageScene s, Graphics2D g, BufferedImage img, Rectangle left, Rectangle right) {
        TeachData d = s.data();
        TeachData.Remap m = d.remap();
        if (m == null) { StageDraw.message(g, left, "no template: nothing to drag"); return; }
        int[] zoom = zoomVertices(s, m.template());
        View2D vl = s.frontView(left, d.positions(), zoom);
        View2D vr = s.frontView(right, d.positions(), zoom);
        s.textured(img, left, vl, d.positions(), d.uv(), 1.0);
        s.textured(img, right, vr, m.positionsAfter(), m.uvAfter(), 1.0);
        g.setStroke(new BasicStroke(2f));
        for (TeachData.TemplateFit t : d.templates()) {
            if (t.name().equals(m.template())) StageDraw.drawCurves(g, vl, t.curves(), StageDraw.TEMPLATE);
        }
        StageDraw.drawCurves(g, vr, m.curvesAfter(), StageDraw.TEMPLATE);
        g.setColor(Color.DARK_GRAY);
        g.drawLine(left.x + left.width, left.y, left.x + left.width, left.y + left.height);
    }

    /** Vertices of the contour a template was fitted to, widened: the zoom of the remap stage. */
    private static int[] zoomVertices(StageScene s, String template) {
        TeachData d = s.data();
        String contour = template.equals("left-eye") ? "LEFT_EYE" : template.equals("right-eye") ? "RIGHT_EYE" : "MOUTH";
        for (TeachData.Contour c : d.contours()) if (c.name().startsWith(contour)) {
            // pad the box by half its size on every side
            double[] p = d.positions();
            double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
            for (int vi : c.vertices()) {
                minX = Math.min(minX, p[3 * vi]); maxX = Math.max(maxX, p[3 * vi]);
                minY = Math.min(minY, p[3 * vi + 1]); maxY = Math.max(maxY, p[3 * vi + 1]);
            }
            double pad = 0.5 * Math.max(maxX - minX, maxY - minY);
            List<Integer> in = new ArrayList<>();
            for (int vi = 0; vi < p.length / 3; vi++) {
                boolean inX = p[3 * vi] >= minX - pad && p[3 * vi] <= maxX + pad;
                if (inX && p[3 * vi + 1] >= minY - pad && p[3 * vi + 1] <= maxY + pad) in.add(vi);
            }
            return in.stream().mapToInt(Integer::intValue).toArray();
        }
        return s.faceVertices();
    }

    private static String caption(TeachData.Remap m, boolean before) {
        if (m == null) return before ? "before" : "after";
        if (m.demo()) {
            return before
                    ? String.format(Locale.ROOT, "demo (nothing dragged) before: %s %s = %.4f", m.template(), m.parameter(), m.before())
                    : String.format(Locale.ROOT, "demo after: %s = %.4f, remapped", m.parameter(), m.after());
        }
        int n = m.changes().size();
        if (m.parameter().equals("open")) {
            return before ? "fitted: " + m.template() + " open" : "your drag: " + m.template() + " closed, remapped";
        }
        return before ? String.format(Locale.ROOT, "fitted: %s %s = %.4f", m.template(), m.parameter(), m.before())
                : String.format(Locale.ROOT, "your drag: %s = %.4f%s, remapped", m.parameter(), m.after(),
                        n > 1 ? " (+" + (n - 1) + " more)" : "");
    }
}
