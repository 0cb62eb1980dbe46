package org.facefit.ui.teach.space;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;

/** The colours, fonts and strokes of the face-space lesson's pictures. */
final class SpaceDraw {
    static final Color BG = new Color(0xF4F4F6), SKIN = new Color(0xE8C4A8), TEXT = new Color(0x202020),
            LANDMARK = new Color(0xE0301E), FIRST = new Color(0x1F4E9C), SECOND = new Color(0xD2691E);
    /** One colour per contour curve or region (eight each), well apart in hue. */
    static final Color[] PALETTE = {new Color(0x1F77B4), new Color(0xFF7F0E), new Color(0x2CA02C), new Color(0xD62728),
        new Color(0x9467BD), new Color(0x8C564B), new Color(0xE377C2), new Color(0x17BECF)};
    static final Font CAPTION = new Font(Font.SANS_SERIF, Font.BOLD, 15), LABEL = new Font(Font.SANS_SERIF, Font.PLAIN, 12);

    private SpaceDraw() { }

    /** A picture filled with the background, with antialiased strokes and text. */
    static BufferedImage blank(int w, int h) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(BG);
        g.fillRect(0, 0, w, h);
        g.dispose();
        return img;
    }

    /** Graphics on img with antialiasing on. */
    static Graphics2D graphics(BufferedImage img) {
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        return g;
    }

    /** The caption line at the top. */
    static void caption(Graphics2D g, String text) {
        g.setFont(CAPTION);
        g.setColor(TEXT);
        g.drawString(text, 12, 22);
    }

    /** A vertex chain of pos in the view. */
    static Path2D chain(FaceView v, double[] pos, int[] vertices, boolean closed) {
        Path2D p = new Path2D.Double();
        for (int k = 0; k < vertices.length; k++) {
            double x = v.sx(pos, vertices[k]), y = v.sy(pos, vertices[k]);
            if (k == 0) p.moveTo(x, y); else p.lineTo(x, y);
        }
        if (closed) p.closePath();
        return p;
    }

    /** A filled dot with a dark rim at vertex v. */
    static void dot(Graphics2D g, FaceView v, double[] pos, int vertex, Color c, double r) {
        Ellipse2D e = new Ellipse2D.Double(v.sx(pos, vertex) - r, v.sy(pos, vertex) - r, 2 * r, 2 * r);
        g.setColor(c);
        g.fill(e);
        g.setColor(TEXT);
        g.setStroke(new BasicStroke(1f));
        g.draw(e);
    }

    /** A legend entry: a colour square and a name, at (x, y) of the text baseline. */
    static void legend(Graphics2D g, int x, int y, Color c, String name) {
        g.setColor(c);
        g.fillRect(x, y - 10, 12, 12);
        g.setColor(TEXT);
        g.setFont(LABEL);
        g.drawString(name, x + 18, y);
    }

    /** Text with a light halo, readable over the shaded face. */
    static void halo(Graphics2D g, String s, double x, double y) {
        g.setColor(new Color(255, 255, 255, 200));
        for (int dx = -1; dx <= 1; dx++) for (int dy = -1; dy <= 1; dy++) g.drawString(s, (float) x + dx, (float) y + dy);
        g.setColor(TEXT);
        g.drawString(s, (float) x, (float) y);
    }
}
