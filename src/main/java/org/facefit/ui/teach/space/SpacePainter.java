package org.facefit.ui.teach.space;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.util.Arrays;
import java.util.Locale;
import java.util.Map;
import java.util.TreeSet;

import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.PcaSpace;
import org.facefit.teach.space.FaceSpaceLesson;
import org.facefit.teach.space.FaceSpaceStage;

/**
 * Draws each stage of the face-space lesson ({@link FaceSpaceStage}) with Java2D: the contour curves
 * on the reference face, a grid of population faces, the face of the mode sliders beside the mean,
 * the regions coloured, the landmarks labelled (front and side), and the proportion's two
 * measurements on the sliders' face ({@link ProportionView}). Headless; used by the lesson window
 * and its exports.
 */
final class SpacePainter {
    /** Columns of the population grid. */
    static final int GRID_COLUMNS = 6;
    /** Margin of the mean-and-modes views, as a share of the panel's smaller side. */
    static final double MODE_ROOM = 0.12;
    /** Coefficients written above the sliders' face. */
    static final int SHOWN_COEFFICIENTS = 8;
    private static final int TOP = 34;

    private final FaceSpaceLesson lesson;
    private final ModeSliders sliders;
    private final int[] tris;
    /** Vertices of every region: the face, which the views frame. */
    private final int[] face;
    private final int[] regionColours;

    SpacePainter(FaceSpaceLesson lesson, ModeSliders sliders) {
        this.lesson = lesson;
        this.sliders = sliders;
        this.tris = lesson.reference().mesh().triangles();
        TreeSet<Integer> all = new TreeSet<>();
        int[] regionOf = new int[lesson.reference().mesh().vertexCount()];
        Arrays.fill(regionOf, -1);
        for (FaceRegion r : FaceRegion.values()) {
            for (int v : lesson.reference().region(r)) {
                all.add(v);
                regionOf[v] = r.ordinal();
            }
        }
        face = all.stream().mapToInt(Integer::intValue).toArray();
        regionColours = new int[tris.length / 3];
        for (int f = 0; f < regionColours.length; f++) {
            int r = regionOf[tris[3 * f]];
            regionColours[f] = r >= 0 ? SpaceDraw.PALETTE[r].getRGB() : SpaceDraw.SKIN.getRGB();
        }
    }

    ModeSliders sliders() { return sliders; }

    FaceSpaceLesson lesson() { return lesson; }

    /** The stage's picture, w by h pixels. */
    BufferedImage render(FaceSpaceStage stage, int w, int h) {
        BufferedImage img = SpaceDraw.blank(w, h);
        Graphics2D g = SpaceDraw.graphics(img);
        Rectangle all = new Rectangle(0, TOP, w, h - TOP);
        Rectangle left = new Rectangle(0, TOP, w / 2, h - TOP), right = new Rectangle(w / 2, TOP, w - w / 2, h - TOP);
        switch (stage) {
            case CURVES -> curves(img, g, all);
            case POPULATION -> population(img, g, all);
            case MODES -> modes(img, g, left, right);
            case REGIONS -> regions(img, g, all);
            case LANDMARKS -> landmarks(img, g, left, right);
            case PROPORTION -> new ProportionView(lesson, sliders.face(), tris, face, sliders.atMean() ? "measured on the mean face"
                    : "measured on the face of the mode sliders (stage 3)").paint(img, g, left, right);
        }
        g.dispose();
        return img;
    }

    private FaceView front(double[] pos, Rectangle r) {
        return FaceView.fit(FaceView.Side.FRONT, pos, face, r, 24);
    }

    private void curves(BufferedImage img, Graphics2D g, Rectangle r) {
        double[] pos = lesson.reference().mesh().positions();
        Rectangle view = new Rectangle(r.x, r.y, r.width - 200, r.height);
        FaceView v = front(pos, view);
        FaceRaster.draw(img, v, pos, tris, null);
        g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        int y = r.y + 30;
        for (ContourCurve c : ContourCurve.values()) {
            Color col = SpaceDraw.PALETTE[c.ordinal()];
            g.setColor(col);
            int[] vs = lesson.reference().curve(c);
            g.draw(SpaceDraw.chain(v, pos, vs, c.closed()));
            SpaceDraw.legend(g, r.x + r.width - 190, y, col, name(c.name()) + " (" + vs.length + ")");
            y += 22;
        }
        SpaceDraw.caption(g, "1. The eight contour curves on the reference face (vertices per curve in brackets)");
    }

    private void population(BufferedImage img, Graphics2D g, Rectangle r) {
        int n = lesson.faces().size(), cols = GRID_COLUMNS, rows = Math.max(1, (n + cols - 1) / cols);
        int cw = r.width / cols, ch = r.height / rows;
        g.setFont(SpaceDraw.LABEL);
        for (int i = 0; i < n; i++) {
            Rectangle cell = new Rectangle(r.x + (i % cols) * cw, r.y + (i / cols) * ch, cw, ch);
            double[] pos = lesson.faces().get(i);
            FaceRaster.draw(img, FaceView.fit(FaceView.Side.FRONT, pos, face, cell, 6), pos, tris, null);
            SpaceDraw.halo(g, "#" + i, cell.x + 4, cell.y + 14);
        }
        SpaceDraw.caption(g, "2. The population: the first " + n + " of " + lesson.space().global().sampleCount()
                + " sampled faces, aligned to the reference");
    }

    private void modes(BufferedImage img, Graphics2D g, Rectangle left, Rectangle right) {
        double[] mean = lesson.space().meanFace(), s = sliders.face();
        PcaSpace sel = sliders.selectedSpace();
        String name = sliders.selected() == null ? "global" : sliders.selected().name().toLowerCase(Locale.ROOT).replace('_', ' ');
        // both sides framed on the mean with room to spare, so that a larger face still fits and sizes compare
        double room = MODE_ROOM * Math.min(left.width, left.height);
        FaceView vm = FaceView.fit(FaceView.Side.FRONT, mean, face, left, room);
        FaceRaster.draw(img, vm, mean, tris, null);
        FaceView vs = FaceView.fit(FaceView.Side.FRONT, mean, face, right, room);
        FaceRaster.draw(img, vs, s, tris, displacementColours(mean, s));
        g.setFont(SpaceDraw.LABEL);
        SpaceDraw.halo(g, "mean face S\u0304", left.x + 12, left.y + 18);
        StringBuilder c = new StringBuilder("S\u0304 + \u03a3 c\u1d62\u221a\u03bb\u1d62 u\u1d62 (" + name + ") with c =");
        for (int i = 0; i < Math.min(sliders.count(), SHOWN_COEFFICIENTS); i++) {
            c.append(String.format(Locale.ROOT, " %+.1f", sliders.get(i)));
        }
        if (sliders.count() > SHOWN_COEFFICIENTS) c.append(" \u2026");
        SpaceDraw.halo(g, c.toString(), right.x + 12, right.y + 18);
        SpaceDraw.halo(g, "colour: distance to the mean, 0 (skin) to " + String.format(Locale.ROOT, "%.1f mm", maxMm(mean, s))
                + " (red)", right.x + 12, right.y + 36);
        SpaceDraw.caption(g, "3. Mean and modes: " + sel.modeCount() + " " + name + " modes keep "
                + String.format(Locale.ROOT, "%.0f%%", 100 * sel.explained(sel.modeCount()))
                + " of the variance; the sliders move " + sliders.count() + (sliders.selected() == null ? "" : ", faded in"));
    }

    private double maxMm(double[] a, double[] b) {
        double m = 0;
        for (int v = 0; v < a.length / 3; v++) m = Math.max(m, dist(a, b, v));
        return m * 100;
    }

    /** Triangle colours from skin (no displacement) to red (the largest, or 5 mm when all are smaller). */
    private int[] displacementColours(double[] a, double[] b) {
        double max = Math.max(maxMm(a, b) / 100, 0.05);
        int[] out = new int[tris.length / 3];
        Color skin = SpaceDraw.SKIN;
        for (int f = 0; f < out.length; f++) {
            double d = (dist(a, b, tris[3 * f]) + dist(a, b, tris[3 * f + 1]) + dist(a, b, tris[3 * f + 2])) / (3 * max);
            double t = Math.min(1, d);
            int red = (int) (skin.getRed() + t * (220 - skin.getRed())), gr = (int) (skin.getGreen() * (1 - t) + 40 * t);
            int bl = (int) (skin.getBlue() * (1 - t) + 40 * t);
            out[f] = red << 16 | gr << 8 | bl;
        }
        return out;
    }

    private static double dist(double[] a, double[] b, int v) {
        double dx = a[3 * v] - b[3 * v], dy = a[3 * v + 1] - b[3 * v + 1], dz = a[3 * v + 2] - b[3 * v + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    private void regions(BufferedImage img, Graphics2D g, Rectangle r) {
        double[] mean = lesson.space().meanFace();
        FaceView v = front(mean, new Rectangle(r.x, r.y, r.width - 260, r.height));
        FaceRaster.draw(img, v, mean, tris, regionColours);
        int y = r.y + 30;
        for (FaceRegion reg : FaceRegion.values()) {
            SpaceDraw.legend(g, r.x + r.width - 250, y, SpaceDraw.PALETTE[reg.ordinal()], String.format(Locale.ROOT,
                    "%s: %d vertices, %d modes", name(reg.name()), lesson.space().region(reg).vertexCount(),
                    lesson.space().region(reg).modeCount()));
            y += 22;
        }
        SpaceDraw.caption(g, "4. The regions of the mean face, each with its own PCA space");
    }

    private void landmarks(BufferedImage img, Graphics2D g, Rectangle left, Rectangle right) {
        double[] mean = lesson.space().meanFace();
        // the side view frames the whole head: the face alone is thin from the side and would be blown up
        FaceView f = front(mean, left), s = FaceView.fit(FaceView.Side.RIGHT, mean, everyVertex(mean), right, 24);
        FaceRaster.draw(img, f, mean, tris, null);
        FaceRaster.draw(img, s, mean, tris, null);
        double cx = left.getCenterX();
        g.setFont(SpaceDraw.LABEL);
        for (Map.Entry<String, Integer> e : lesson.landmarks().entrySet()) {
            int v = e.getValue();
            SpaceDraw.dot(g, f, mean, v, SpaceDraw.LANDMARK, 3.5);
            double x = f.sx(mean, v), y = f.sy(mean, v) + 4;
            int tw = g.getFontMetrics().stringWidth(e.getKey());
            SpaceDraw.halo(g, e.getKey(), x < cx - 2 ? x - tw - 6 : x + 6, y);
            if (!e.getKey().endsWith("_l")) {
                SpaceDraw.dot(g, s, mean, v, SpaceDraw.LANDMARK, 3.5);
                SpaceDraw.halo(g, e.getKey(), s.sx(mean, v) + 6, s.sy(mean, v) + 4);
            }
        }
        SpaceDraw.caption(g, "5. " + lesson.landmarks().size() + " anthropometric landmarks on the mean face (front; right side)");
    }

    private static int[] everyVertex(double[] pos) {
        int[] all = new int[pos.length / 3];
        for (int i = 0; i < all.length; i++) all[i] = i;
        return all;
    }

    /** LEFT_EYE → left eye. */
    static String name(String constant) {
        return constant.toLowerCase(Locale.ROOT).replace('_', ' ');
    }
}
