package org.facefit.ui.teach.space;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.teach.space.FaceSpaceLesson;

/**
 * The proportion stage's picture: the lesson's proportion (the nasal index al-al / n-sn by default)
 * measured on the mode sliders' face, its two measurements drawn as segments between their
 * landmarks (numerator blue, denominator orange), and a panel with both measurements, the ratio, its
 * norm, SD and z-score (the second paper's §2, Farkas's proportion table).
 */
final class ProportionView {
    private final FaceSpaceLesson lesson;
    private final double[] pos;
    private final int[] tris, face;
    private final String note;

    /** @param note which face {@code pos} is, shown under the numbers */
    ProportionView(FaceSpaceLesson lesson, double[] pos, int[] tris, int[] face, String note) {
        this.lesson = lesson;
        this.note = note;
        this.pos = pos;
        this.tris = tris;
        this.face = face;
    }

    /** The proportion of the lesson measured on this view's face, or null when the set has none of that id. */
    AnthropometryReport.ProportionValue proportion(AnthropometryReport r) {
        return r.proportions().stream().filter(p -> p.proportion().id().equals(lesson.proportion())).findFirst().orElse(null);
    }

    void paint(BufferedImage img, Graphics2D g, Rectangle left, Rectangle right) {
        AnthropometryReport r = new FaceMeasurer(lesson.mean().set(), lesson.mean().mmPerUnit()).measure(pos, lesson.landmarks());
        FaceView v = FaceView.fit(FaceView.Side.FRONT, pos, face, left, 24);
        FaceRaster.draw(img, v, pos, tris, null);
        AnthropometryReport.ProportionValue p = proportion(r);
        SpaceDraw.caption(g, "6. A proportion: " + lesson.proportion() + (p == null ? " (not in this constraint set)"
                : " = " + p.proportion().numerator() + " / " + p.proportion().denominator()));
        if (p == null) return;
        AnthropometryReport.MeasuredValue num = measured(r, p.proportion().numerator());
        AnthropometryReport.MeasuredValue den = measured(r, p.proportion().denominator());
        segment(g, v, num, SpaceDraw.FIRST);
        segment(g, v, den, SpaceDraw.SECOND);
        int x = right.x + 20, y = right.y + 40;
        g.setFont(SpaceDraw.CAPTION);
        List<String[]> lines = List.of(
                line(p.proportion().numerator(), num),
                line(p.proportion().denominator(), den),
                new String[] {"ratio", String.format(Locale.ROOT, "%s = %.3f", lesson.proportion(), p.value())},
                new String[] {"norm", String.format(Locale.ROOT, "%.3f \u00b1 %.3f%s (%s)", p.proportion().mean(), p.sd(),
                        p.sdEstimated() ? " estimated" : "", p.proportion().sex())},
                new String[] {"z-score", String.format(Locale.ROOT, "%+.2f", p.z())});
        Color[] colours = {SpaceDraw.FIRST, SpaceDraw.SECOND, SpaceDraw.TEXT, SpaceDraw.TEXT, SpaceDraw.TEXT};
        for (int i = 0; i < lines.size(); i++) {
            g.setColor(colours[i]);
            g.drawString(lines.get(i)[0], x, y);
            g.drawString(lines.get(i)[1], x + 110, y);
            y += 30;
        }
        g.setFont(SpaceDraw.LABEL);
        g.setColor(SpaceDraw.TEXT);
        g.drawString(note, x, y + 10);
        zBar(g, x, y + 40, Math.min(360, right.width - 60), p.z());
    }

    private static String[] line(String id, AnthropometryReport.MeasuredValue m) {
        if (m == null) return new String[] {id, "not measured"};
        String z = Double.isNaN(m.z()) ? "" : String.format(Locale.ROOT, ", z %+.2f", m.z());
        return new String[] {id, String.format(Locale.ROOT, "%.1f %s (norm %.1f%s)", m.value(), m.measurement().unit(),
                m.measurement().mean(), z)};
    }

    private static AnthropometryReport.MeasuredValue measured(AnthropometryReport r, String id) {
        return r.measurements().stream().filter(m -> m.measurement().id().equals(id)).findFirst().orElse(null);
    }

    /** The measurement's landmarks joined by a thick segment, with dots and labels. */
    private void segment(Graphics2D g, FaceView v, AnthropometryReport.MeasuredValue m, Color c) {
        if (m == null || m.missing() != null) return;
        Map<String, Integer> lm = lesson.landmarks();
        Integer a = lm.get(m.measurement().from()), b = lm.get(m.measurement().to().get(0));
        if (a == null || b == null) return;
        g.setColor(c);
        g.setStroke(new BasicStroke(3.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.drawLine((int) v.sx(pos, a), (int) v.sy(pos, a), (int) v.sx(pos, b), (int) v.sy(pos, b));
        g.setFont(SpaceDraw.LABEL);
        for (int vertex : new int[] {a, b}) {
            SpaceDraw.dot(g, v, pos, vertex, c, 4.5);
        }
        SpaceDraw.halo(g, m.measurement().from(), v.sx(pos, a) + 7, v.sy(pos, a) - 6);
        SpaceDraw.halo(g, m.measurement().to().get(0), v.sx(pos, b) + 7, v.sy(pos, b) - 6);
    }

    /** A bar from −3 to +3 SD with the z-score marked (the ±2 band shaded). */
    private static void zBar(Graphics2D g, int x, int y, int w, double z) {
        g.setColor(new Color(0xDDE6F2));
        g.fillRect(x + w / 6, y, 4 * w / 6, 14);
        g.setColor(SpaceDraw.TEXT);
        g.setStroke(new BasicStroke(1f));
        g.drawRect(x, y, w, 14);
        for (int k = -3; k <= 3; k++) {
            int tx = x + (k + 3) * w / 6;
            g.drawLine(tx, y + 14, tx, y + 19);
            g.drawString(Integer.toString(k), tx - 4, y + 32);
        }
        if (Double.isNaN(z)) return;
        int zx = x + (int) Math.round((Math.max(-3.3, Math.min(3.3, z)) + 3) * w / 6);
        g.setColor(SpaceDraw.LANDMARK);
        g.fillRect(zx - 2, y - 4, 5, 22);
    }
}
