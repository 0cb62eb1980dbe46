package org.facefit.ui.edit;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.AffineTransform;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import org.facefit.correspond.TexturePoint;

/**
 * A square in the texture panel's top-right corner showing the selected point's neighbourhood
 * {@link #MAGNIFICATION} times larger than the panel does (at least {@link #MIN_PIXELS_PER_TEXEL} screen
 * pixels per texture pixel), with a cross at the point: where exactly it sits on the eye or lip corner.
 */
final class TextureLoupe {
    static final int SIZE = 140, MARGIN = 8;
    static final double MAGNIFICATION = 4, MIN_PIXELS_PER_TEXEL = 4, MAX_PIXELS_PER_TEXEL = 48;

    private TextureLoupe() {
    }

    static void paint(Graphics2D g0, TexturePanel panel, EditController controller) {
        int id = controller.selectedId();
        if (panel.image() == null || id < 0 || !controller.model().correspondences().contains(id)) return;
        if (panel.getWidth() < 2 * SIZE || panel.getHeight() < 2 * SIZE) return;
        TexturePoint p = controller.model().correspondences().byId(id).texture();
        double k = Math.max(MIN_PIXELS_PER_TEXEL, Math.min(MAX_PIXELS_PER_TEXEL, panel.scale() * MAGNIFICATION));
        int x0 = panel.getWidth() - SIZE - MARGIN, y0 = MARGIN;
        Graphics2D g = (Graphics2D) g0.create();
        Shape box = new Rectangle2D.Double(x0, y0, SIZE, SIZE);
        g.setColor(Color.BLACK);
        g.fill(box);
        g.clip(box);
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
        double cx = x0 + SIZE / 2.0, cy = y0 + SIZE / 2.0;
        g.drawImage(panel.image(), new AffineTransform(k, 0, 0, k, cx - p.x() * k, cy - p.y() * k), null);
        g.setColor(new Color(Palette.of(id)));
        g.setStroke(new BasicStroke(1f));
        g.draw(new Line2D.Double(cx - SIZE / 2.0, cy, cx - 4, cy));
        g.draw(new Line2D.Double(cx + 4, cy, cx + SIZE / 2.0, cy));
        g.draw(new Line2D.Double(cx, cy - SIZE / 2.0, cx, cy - 4));
        g.draw(new Line2D.Double(cx, cy + 4, cx, cy + SIZE / 2.0));
        g.setColor(Color.WHITE);
        g.drawString(String.format("%d  ×%.0f", id, k), x0 + 4, y0 + SIZE - 5);
        g.dispose();
        g0.setColor(Color.WHITE);
        g0.draw(box);
    }
}
