package org.facefit.ui.edit;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Point2D;

/**
 * How a suggested point that the operator has not touched yet is drawn ({@link SuggestionMarks}):
 * on the texture a hollow dashed ring in the point's colour around a small dot, over a dark ring for
 * contrast; in the 3D view the point's colour dimmed ({@link #dimmed}). A legend in the texture
 * panel's corner names the look.
 */
public final class SuggestedMarker {
    /** The tooltip over a suggested point and the gist of the legend. */
    public static final String TOOLTIP = "suggested, not checked yet (dashed ring) — move it to confirm or correct it";
    /** Dash and gap of the ring, screen pixels. */
    static final float DASH = 2.5f;
    /** How much of the point's colour the 3D view keeps for a suggested point (the rest: {@link #DIM_TO}). */
    static final double DIM_KEEP = 0.45;
    static final int DIM_TO = 0x505050;

    private SuggestedMarker() { }

    /** A dashed ring of radius {@code r} (component pixels) at {@code p}. */
    static void paint(Graphics2D g, Point2D p, double r, Color colour) {
        Ellipse2D ring = new Ellipse2D.Double(p.getX() - r, p.getY() - r, 2 * r, 2 * r);
        g.setColor(Color.BLACK);
        g.setStroke(new BasicStroke(3f));
        g.draw(ring);
        g.setColor(colour);
        g.setStroke(new BasicStroke(1.6f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, new float[] {DASH, DASH}, 0f));
        g.draw(ring);
        g.setStroke(new BasicStroke(1f));
        double d = Math.max(1, r / 3);
        g.fill(new Ellipse2D.Double(p.getX() - d, p.getY() - d, 2 * d, 2 * d));
    }

    /** The legend in the top-left corner: a dashed ring and how many points are drawn so (the tooltip says more). */
    static void legend(Graphics2D g, int count) {
        String s = count + " suggested, not checked yet";
        int w = g.getFontMetrics().stringWidth(s) + 30, h = g.getFontMetrics().getHeight() + 6;
        g.setColor(new Color(0, 0, 0, 170));
        g.fillRoundRect(4, 4, w, h, 6, 6);
        paint(g, new Point2D.Double(15, 4 + h / 2.0), 5, Color.WHITE);
        g.setColor(Color.WHITE);
        g.drawString(s, 26, 4 + h - 6 - g.getFontMetrics().getDescent() + 3);
    }

    /** The 3D view's colour of a suggested point: {@code rgb} dimmed towards grey. */
    public static int dimmed(int rgb) {
        int out = 0;
        for (int shift = 0; shift <= 16; shift += 8) {
            int a = (rgb >> shift) & 255, b = (DIM_TO >> shift) & 255;
            out |= (int) Math.round(DIM_KEEP * a + (1 - DIM_KEEP) * b) << shift;
        }
        return out;
    }
}
