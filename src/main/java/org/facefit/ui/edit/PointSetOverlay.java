package org.facefit.ui.edit;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;

/** Draws the Point set tool's band and its three anchor handles (E: left eye, E: right eye, M: mouth) over the texture. */
final class PointSetOverlay {
    /** Radius of an anchor handle, screen pixels. */
    static final double HANDLE = 8;
    private static final Color ANCHOR = new Color(0xFFD000);
    private static final String[] NAMES = {"L", "R", "M"};

    private PointSetOverlay() {
    }

    static void paint(Graphics2D g, PointSetState set, TexturePanel panel) {
        double[] band = set.band();
        if (band != null) {
            Point2D a = panel.toComponent(band[0], band[1]), b = panel.toComponent(band[2], band[3]);
            Rectangle2D r = new Rectangle2D.Double(Math.min(a.getX(), b.getX()), Math.min(a.getY(), b.getY()),
                    Math.abs(a.getX() - b.getX()), Math.abs(a.getY() - b.getY()));
            g.setColor(new Color(255, 255, 255, 40));
            g.fill(r);
            g.setColor(Color.WHITE);
            g.setStroke(new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 4f, new float[] {4f, 3f}, 0f));
            g.draw(r);
        }
        double[] an = set.anchors();
        if (an == null) return;
        Path2D tri = new Path2D.Double();
        for (int k = 0; k < 3; k++) {
            Point2D p = panel.toComponent(an[2 * k], an[2 * k + 1]);
            if (k == 0) tri.moveTo(p.getX(), p.getY());
            else tri.lineTo(p.getX(), p.getY());
        }
        tri.closePath();
        g.setColor(new Color(0xFF, 0xD0, 0x00, 200));
        g.setStroke(new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 4f, new float[] {6f, 4f}, 0f));
        g.draw(tri);
        g.setStroke(new BasicStroke(2f));
        for (int k = 0; k < 3; k++) {
            Point2D p = panel.toComponent(an[2 * k], an[2 * k + 1]);
            Ellipse2D h = new Ellipse2D.Double(p.getX() - HANDLE, p.getY() - HANDLE, 2 * HANDLE, 2 * HANDLE);
            g.setColor(new Color(0xFF, 0xD0, 0x00, 90));
            g.fill(h);
            g.setColor(Color.BLACK);
            g.draw(h);
            g.setColor(ANCHOR);
            g.draw(new Ellipse2D.Double(p.getX() - HANDLE + 2, p.getY() - HANDLE + 2, 2 * HANDLE - 4, 2 * HANDLE - 4));
            g.drawString(NAMES[k], (float) (p.getX() + HANDLE + 2), (float) (p.getY() + HANDLE + 2));
        }
    }
}
