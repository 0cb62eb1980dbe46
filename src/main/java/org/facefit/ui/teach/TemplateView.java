package org.facefit.ui.teach;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.util.Locale;

import org.facefit.teach.TeachData;

/**
 * Stage 8, template fit (paper §4.4, Eq. 2): the fitted parabolic curves over the textured face with
 * the contour vertices they were fitted to, and the fitted parameters.
 */
final class TemplateView implements StageView {
    @Override
    public void paint(StageScene s, Graphics2D g, BufferedImage img, Panels p) {
        fit(s, g, img, p.all());
        StageDraw.caption(g, p.width(), caption(s.data()), null);
    }

    private static void fit(StageScene s, Graphics2D g, BufferedImage img, Rectangle r) {
        TeachData d = s.data();
        View2D v = s.frontView(r, d.positions(), s.faceVertices());
        s.textured(img, r, v, d.positions(), d.uv(), 1.0);
        g.setStroke(new BasicStroke(2.5f));
        for (TeachData.TemplateFit t : d.templates()) StageDraw.drawCurves(g, v, t.curves(), StageDraw.TEMPLATE);
        for (TeachData.Contour c : d.contours()) {
            if (c == d.border()) continue;
            for (int vi : c.vertices()) {
                StageDraw.dot(g, v.sx(d.positions()[3 * vi]), v.sy(d.positions()[3 * vi + 1]), 4, StageDraw.CONTOUR, null);
            }
        }
        if (d.templates().isEmpty()) { StageDraw.message(g, r, "no mouth or eye contour: no template to fit"); return; }
        // the fitted parameters (non-zero ones; a closed mouth has no upper/lower curves)
        g.setFont(g.getFont().deriveFont(Font.PLAIN, 12f));
        int y = r.y + 18;
        for (TeachData.TemplateFit t : d.templates()) {
            StringBuilder sb = new StringBuilder(t.name()).append(':');
            for (int i = 0; i < t.parameters().size(); i++) {
                if (t.values()[i] != 0) sb.append(String.format(Locale.ROOT, "  %s=%.4f", t.parameters().get(i), t.values()[i]));
            }
            g.setColor(new Color(255, 255, 255, 200));
            g.fillRect(r.x + 6, y - 13, g.getFontMetrics().stringWidth(sb.toString()) + 8, 17);
            g.setColor(StageDraw.TEXT);
            g.drawString(sb.toString(), r.x + 10, y);
            y += 19;
        }
    }

    private static String caption(TeachData d) {
        StringBuilder sb = new StringBuilder("template fit:");
        for (TeachData.TemplateFit t : d.templates()) sb.append(String.format(Locale.ROOT, " %s rms %.4f", t.name(), t.rms()));
        return sb.toString();
    }
}
