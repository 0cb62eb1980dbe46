package org.facefit.ui.teach;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.util.List;

/** The colours and Java2D strokes the stage views share: dots, captions, loops, curves. */
final class StageDraw {
    static final Color BG = new Color(0xF4F4F6), MESH = new Color(0xB8BCC8), BORDER = new Color(0x1F4E9C),
            FEATURE = new Color(0xE0301E), CONTOUR = new Color(0x1E9C5A), CHOSEN = new Color(0xFF8C00),
            TEXT = new Color(0x202020), TEMPLATE = new Color(0x00B7FF);

    private StageDraw() { }

    /** Thousands of thin edges: drawn without antialiasing (several times faster; the lines are 1 px anyway). */
    static void drawFast(Graphics2D g, Shape s) {
        Object aa = g.getRenderingHint(RenderingHints.KEY_ANTIALIASING);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_OFF);
        g.draw(s);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, aa);
    }

    /** A copy of g clipped to r (left to the garbage collector; Java2D copies hold no native resources here). */
    static Graphics2D clip(Graphics2D g, Rectangle r) {
        Graphics2D c = (Graphics2D) g.create();
        c.clip(r);
        return c;
    }

    /** Curves sampled as #N by 3 points, in the front view. */
    static void drawCurves(Graphics2D g, View2D v, List<double[]> curves, Color c) {
        if (curves == null) return;
        g.setColor(c);
        for (double[] p : curves) {
            Path2D path = new Path2D.Double();
            for (int k = 0; k < p.length / 3; k++) {
                if (k == 0) path.moveTo(v.sx(p[0]), v.sy(p[1])); else path.lineTo(v.sx(p[3 * k]), v.sy(p[3 * k + 1]));
            }
            g.draw(path);
        }
    }

    /** A closed loop of vertices of the #V by 2 points f. */
    static Path2D loop2(View2D v, double[] f, int[] loop) {
        Path2D p = new Path2D.Double();
        for (int k = 0; k < loop.length; k++) {
            double x = v.sx(f[2 * loop[k]]), y = v.sy(f[2 * loop[k] + 1]);
            if (k == 0) p.moveTo(x, y); else p.lineTo(x, y);
        }
        p.closePath();
        return p;
    }

    static void dot(Graphics2D g, double x, double y, double size, Color c, String label) {
        g.setColor(c);
        g.fill(new Ellipse2D.Double(x - size / 2, y - size / 2, size, size));
        g.setColor(Color.WHITE);
        g.setStroke(new BasicStroke(1f));
        g.draw(new Ellipse2D.Double(x - size / 2, y - size / 2, size, size));
        if (label != null) {
            g.setFont(g.getFont().deriveFont(Font.PLAIN, 9f));
            g.setColor(Color.BLACK);
            g.drawString(label, (float) (x + size / 2 + 1), (float) (y - 2));
        }
    }

    /** The caption line above the left and (if not null) the right panel. */
    static void caption(Graphics2D g, int width, String left, String right) {
        g.setColor(TEXT);
        g.setFont(g.getFont().deriveFont(Font.BOLD, 13f));
        g.drawString(left, 10, 16);
        if (right != null) g.drawString(right, width / 2 + 10, 16);
    }

    static void message(Graphics2D g, Rectangle r, String text) {
        g.setColor(TEXT);
        g.drawString(text, r.x + 20, r.y + r.height / 2);
    }

    static int blend(int c, int bg, double a) {
        int r = (int) (((c >> 16) & 255) * a + ((bg >> 16) & 255) * (1 - a));
        int g = (int) (((c >> 8) & 255) * a + ((bg >> 8) & 255) * (1 - a));
        int b = (int) ((c & 255) * a + (bg & 255) * (1 - a));
        return 0xFF000000 | r << 16 | g << 8 | b;
    }
}
