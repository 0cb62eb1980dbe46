package org.facefit.ui.teach.craft;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.facefit.craft.AnthropometricTargets;
import org.facefit.craft.PullMode;
import org.facefit.craft.PullStages;
import org.facefit.teach.craft.PullStage;
import org.facefit.teach.craft.PullTables;
import org.facefit.ui.teach.space.FaceRaster;
import org.facefit.ui.teach.space.FaceView;

/**
 * Draws each {@link PullStage} of one pull: the face seen from the front and from its right (the
 * pull often has depth), the ROI and the SOI with its peeling weights, the targets, the FAE landmarks
 * and targets, and each mode's result coloured by the change from the face before the pull on one
 * scale for all modes ({@link Heat}). Every panel is framed on the face's vertices before the pull, so
 * panels compare. Headless (Java2D only).
 */
final class PullPainter {
    static final Color BG = new Color(0xF4F4F6), SKIN = new Color(0xE8C4A8), ROI = new Color(0xA8C8EC), FIXED = new Color(0x8C8C96),
            TEXT = new Color(0x202020), GRAB = new Color(0xD02020), TARGET = new Color(0x101010), CO = new Color(0x1E9A3C);
    /** Space for a panel's caption (pixels). */
    static final int CAPTION = 22;
    /** Space for the key at the bottom (pixels). */
    static final int LEGEND = 40;

    private final PullStages stages;
    private final int[] triangles, frame;
    private final double scale;

    /**
     * @param triangles the face's triangles
     * @param frame     the vertices every panel is fitted to (the face regions)
     */
    PullPainter(PullStages stages, int[] triangles, int[] frame) {
        this.stages = stages;
        this.triangles = triangles;
        this.frame = frame;
        double[] d = stages.pull();
        scale = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }

    PullStages stages() { return stages; }

    BufferedImage render(PullStage stage, int w, int h) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(BG);
        g.fillRect(0, 0, w, h);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 14));
        Rectangle area = new Rectangle(0, 0, w, h - LEGEND);
        switch (stage) {
            case SOI -> {
                Rectangle[] r = columns(area, 2);
                for (int k = 0; k < 2; k++) soi(img, g, r[k], k == 0 ? FaceView.Side.FRONT : FaceView.Side.RIGHT);
            }
            case SOLVE -> {
                Rectangle[] r = columns(area, 2);
                for (int k = 0; k < 2; k++) solve(img, g, r[k], k == 0 ? FaceView.Side.FRONT : FaceView.Side.RIGHT);
            }
            case FAE -> {
                Rectangle[] r = columns(area, 2);
                for (int k = 0; k < 2; k++) fae(img, g, r[k], k == 0 ? FaceView.Side.FRONT : FaceView.Side.RIGHT);
            }
            case WORKING_REGION, REGIONAL, GLOBAL -> mode(img, g, area, PullTables.modeOf(stage));
            case COMPARE -> compare(img, g, area);
            default -> throw new IllegalArgumentException(stage.name());
        }
        Rectangle bar = new Rectangle(20, h - LEGEND + 8, Math.min(360, w / 2 - 40), 14);
        switch (stage) {
            case SOI -> {
                Heat.legend(g, bar, "peeling weight w: 0", "1");
                swatch(g, bar.x + bar.width + 30, bar.y, ROI, "region of interest");
                swatch(g, bar.x + bar.width + 190, bar.y, FIXED, "fixed ring");
            }
            case FAE -> {
                int x = 20, y = bar.y + 7;
                dot(g, x + 5, y, 5, GRAB);
                g.drawString("landmark", x + 16, y + 5);
                dot(g, x + 105, y, 4, CO);
                g.drawString("co-landmark", x + 116, y + 5);
                cross(g, x + 225, y, 5, TARGET);
                g.drawString("its target (Eq. 1)", x + 236, y + 5);
            }
            default -> Heat.legend(g, bar, "change: 0", String.format(Locale.ROOT, "%.2f mm (the pull) and more",
                    scale * PullTables.MM_PER_UNIT));
        }
        g.dispose();
        return img;
    }

    private static Rectangle[] columns(Rectangle a, int n) {
        Rectangle[] r = new Rectangle[n];
        for (int k = 0; k < n; k++) r[k] = new Rectangle(a.x + a.width * k / n, a.y, a.width / n, a.height);
        return r;
    }

    /** The panel's face area under its caption, fitted to the frame vertices of the face before the pull. */
    private FaceView view(Graphics2D g, Rectangle r, FaceView.Side side, String caption) {
        g.setColor(TEXT);
        g.drawString(caption, r.x + 10, r.y + 16);
        Rectangle face = new Rectangle(r.x, r.y + CAPTION, r.width, r.height - CAPTION);
        return FaceView.fit(side, stages.before(), frame, face, 12);
    }

    private static String side(FaceView.Side s) { return s == FaceView.Side.FRONT ? "front" : "from the right"; }

    private void soi(BufferedImage img, Graphics2D g, Rectangle r, FaceView.Side side) {
        FaceView v = view(g, r, side, "before the pull, " + side(side) + ": ROI " + stages.roi().length + " vertices, SOI "
                + stages.constrained().length);
        Set<Integer> roi = set(stages.roi()), fixed = set(stages.roiFixed());
        int[] col = new int[triangles.length / 3];
        for (int f = 0; f < col.length; f++) {
            int a = triangles[3 * f], b = triangles[3 * f + 1], c = triangles[3 * f + 2];
            boolean anyFixed = fixed.contains(a) || fixed.contains(b) || fixed.contains(c);
            boolean in = roi.contains(a) && roi.contains(b) && roi.contains(c);
            col[f] = (anyFixed ? FIXED : in ? ROI : SKIN).getRGB();
        }
        double[] p = stages.before();
        FaceRaster.draw(img, v, p, triangles, col);
        int[] c = stages.constrained();
        for (int i = 0; i < c.length; i++) dot(g, v, p, c[i], 4, Heat.colour(stages.peel()[i]));
        grabbed(g, v, p);
    }

    private void solve(BufferedImage img, Graphics2D g, Rectangle r, FaceView.Side side) {
        double[] x = stages.byMode().get(PullMode.NONE);
        FaceView v = view(g, r, side, String.format(Locale.ROOT, "Laplacian solve, %s: largest change %.2f mm", side(side),
                PullTables.largestChange(stages, PullMode.NONE) * PullTables.MM_PER_UNIT));
        FaceRaster.draw(img, v, x, triangles, Heat.triangles(triangles, x, stages.before(), scale));
        double[] t = stages.targets();
        for (int i = 0; i < stages.constrained().length; i++) cross(g, v.sx(t, i), v.sy(t, i), 4, TARGET);
        grabbed(g, v, stages.before());
    }

    private void fae(BufferedImage img, Graphics2D g, Rectangle r, FaceView.Side side) {
        List<AnthropometricTargets.Term> terms = stages.faeTerms();
        FaceView v = view(g, r, side, "FAE, " + side(side) + ": " + terms.size() + " terms"
                + (terms.isEmpty() ? " (no landmark in the ROI)" : ""));
        Set<Integer> roi = set(stages.roi());
        int[] col = new int[triangles.length / 3];
        for (int f = 0; f < col.length; f++) {
            boolean in = roi.contains(triangles[3 * f]) && roi.contains(triangles[3 * f + 1]) && roi.contains(triangles[3 * f + 2]);
            col[f] = (in ? ROI : SKIN).getRGB();
        }
        double[] p = stages.before(), ft = stages.faeTargets();
        FaceRaster.draw(img, v, p, triangles, col);
        g.setStroke(new BasicStroke(1.5f));
        Set<String> labelled = new HashSet<>();
        for (int k = 0; k < terms.size(); k++) {
            AnthropometricTargets.Term t = terms.get(k);
            g.setColor(TARGET);
            g.drawLine((int) v.sx(p, t.vertex()), (int) v.sy(p, t.vertex()), (int) v.sx(ft, k), (int) v.sy(ft, k));
            cross(g, v.sx(ft, k), v.sy(ft, k), 5, TARGET);
            dot(g, v, p, t.coVertex(), 4, CO);
            dot(g, v, p, t.vertex(), 5, GRAB);
            if (labelled.add(t.landmark())) {
                g.setColor(TEXT);
                g.drawString(t.landmark(), (int) v.sx(p, t.vertex()) + 7, (int) v.sy(p, t.vertex()) - 5);
            }
        }
    }

    private void mode(BufferedImage img, Graphics2D g, Rectangle area, PullMode m) {
        Rectangle[] r = columns(area, 3);
        face(img, g, r[0], FaceView.Side.FRONT, PullMode.NONE, "unrectified (Laplacian solve)");
        if (!stages.byMode().containsKey(m)) {
            g.setColor(TEXT);
            g.drawString("no face space: this mode is unavailable", r[1].x + 10, r[1].y + 40);
            return;
        }
        String region = stages.region() == null ? "" : ", region " + stages.region().name().toLowerCase(Locale.ROOT).replace('_', ' ');
        face(img, g, r[1], FaceView.Side.FRONT, m, m.id() + region);
        face(img, g, r[2], FaceView.Side.RIGHT, m, m.id() + ", from the right");
    }

    private void compare(BufferedImage img, Graphics2D g, Rectangle area) {
        List<PullMode> modes = List.copyOf(stages.byMode().keySet());
        int n = modes.size();
        Rectangle[] cols = columns(area, n);
        for (int k = 0; k < n; k++) {
            Rectangle c = cols[k];
            Rectangle top = new Rectangle(c.x, c.y, c.width, c.height / 2), bottom = new Rectangle(c.x, c.y + c.height / 2, c.width,
                    c.height - c.height / 2);
            face(img, g, top, FaceView.Side.FRONT, modes.get(k), modes.get(k).id());
            face(img, g, bottom, FaceView.Side.RIGHT, modes.get(k), "from the right");
        }
    }

    /** The face of mode {@code m}, coloured by its change, with the largest change in the caption. */
    private void face(BufferedImage img, Graphics2D g, Rectangle r, FaceView.Side side, PullMode m, String caption) {
        double[] x = stages.byMode().get(m);
        FaceView v = view(g, r, side, String.format(Locale.ROOT, "%s: max %.2f mm", caption,
                PullTables.largestChange(stages, m) * PullTables.MM_PER_UNIT));
        FaceRaster.draw(img, v, x, triangles, Heat.triangles(triangles, x, stages.before(), scale));
        grabbed(g, v, stages.before());
    }

    /** The grabbed vertex (red ring) and the pull (arrow to its target). */
    private void grabbed(Graphics2D g, FaceView v, double[] p) {
        int h = stages.handle().vertex();
        double[] d = stages.pull();
        double[] to = {p[3 * h] + d[0], p[3 * h + 1] + d[1], p[3 * h + 2] + d[2]};
        double x0 = v.sx(p, h), y0 = v.sy(p, h), x1 = v.sx(to, 0), y1 = v.sy(to, 0);
        g.setColor(GRAB);
        g.setStroke(new BasicStroke(2f));
        g.drawOval((int) x0 - 7, (int) y0 - 7, 14, 14);
        g.drawLine((int) x0, (int) y0, (int) x1, (int) y1);
        double a = Math.atan2(y1 - y0, x1 - x0);
        for (double s : new double[] {-0.5, 0.5}) {
            g.drawLine((int) x1, (int) y1, (int) (x1 - 8 * Math.cos(a + s)), (int) (y1 - 8 * Math.sin(a + s)));
        }
        g.setStroke(new BasicStroke(1f));
    }

    private static void dot(Graphics2D g, FaceView v, double[] p, int vertex, int radius, Color c) {
        dot(g, (int) Math.round(v.sx(p, vertex)), (int) Math.round(v.sy(p, vertex)), radius, c);
    }

    private static void swatch(Graphics2D g, int x, int y, Color c, String label) {
        g.setColor(c);
        g.fillRect(x, y, 14, 14);
        g.setColor(TEXT);
        g.drawRect(x, y, 14, 14);
        g.drawString(label, x + 20, y + 12);
    }

    private static void dot(Graphics2D g, int x, int y, int radius, Color c) {
        g.setColor(c);
        g.fillOval(x - radius, y - radius, 2 * radius, 2 * radius);
        g.setColor(TARGET);
        g.drawOval(x - radius, y - radius, 2 * radius, 2 * radius);
    }

    private static void cross(Graphics2D g, double x, double y, int s, Color c) {
        g.setColor(c);
        g.drawLine((int) x - s, (int) y - s, (int) x + s, (int) y + s);
        g.drawLine((int) x - s, (int) y + s, (int) x + s, (int) y - s);
    }

    private static Set<Integer> set(int[] a) {
        Set<Integer> s = new HashSet<>();
        for (int v : a) s.add(v);
        return s;
    }
}
