package org.facefit.ui.teach.craft;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Rectangle;

/**
 * The colour scale of a vertex's change: 0 the skin colour, then yellow, then red at the scale's top
 * and beyond (one scale for every mode, so the modes compare); a triangle takes the mean change of
 * its corners.
 */
final class Heat {
    private static final int[][] STOPS = {{0xE8, 0xC4, 0xA8}, {0xF5, 0xC8, 0x3C}, {0xC8, 0x1E, 0x1E}};

    private Heat() {
    }

    /** The colour of {@code t} in [0, 1] (clamped). */
    static Color colour(double t) {
        double u = Math.max(0, Math.min(1, t)) * (STOPS.length - 1);
        int i = Math.min(STOPS.length - 2, (int) u);
        double f = u - i;
        int[] a = STOPS[i], b = STOPS[i + 1];
        return new Color((int) Math.round(a[0] + f * (b[0] - a[0])), (int) Math.round(a[1] + f * (b[1] - a[1])),
                (int) Math.round(a[2] + f * (b[2] - a[2])));
    }

    /** One RGB per triangle: the mean change of its corners from {@code before} over {@code scale}. */
    static int[] triangles(int[] tris, double[] x, double[] before, double scale) {
        int n = x.length / 3;
        double[] d = new double[n];
        for (int v = 0; v < n; v++) {
            double dx = x[3 * v] - before[3 * v], dy = x[3 * v + 1] - before[3 * v + 1], dz = x[3 * v + 2] - before[3 * v + 2];
            d[v] = Math.sqrt(dx * dx + dy * dy + dz * dz);
        }
        int[] out = new int[tris.length / 3];
        double s = scale > 0 ? scale : 1;
        for (int f = 0; f < out.length; f++) {
            out[f] = colour((d[tris[3 * f]] + d[tris[3 * f + 1]] + d[tris[3 * f + 2]]) / 3 / s).getRGB();
        }
        return out;
    }

    /** The scale as a bar labelled {@code low} at its left end and {@code high} at its right. */
    static void legend(Graphics2D g, Rectangle r, String low, String high) {
        for (int x = 0; x < r.width; x++) {
            g.setColor(colour(x / (double) (r.width - 1)));
            g.fillRect(r.x + x, r.y, 1, r.height);
        }
        g.setColor(PullPainter.TEXT);
        g.drawRect(r.x, r.y, r.width, r.height);
        g.drawString(low, r.x, r.y + r.height + 14);
        g.drawString(high, r.x + r.width - g.getFontMetrics().stringWidth(high), r.y + r.height + 14);
    }
}
