package org.facefit.ui.scan;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.function.Supplier;
import javax.swing.JComponent;

/** Draws one preview image scaled to fit (nearest neighbour: the columns stay crisp), with a caption. */
final class ImagePanel extends JComponent {
    private final String caption;
    private final Supplier<ScanPreview> preview;
    private final boolean range;

    ImagePanel(String caption, Supplier<ScanPreview> preview, boolean range) {
        this.caption = caption;
        this.preview = preview;
        this.range = range;
        setPreferredSize(new Dimension(540, 200));
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        g.setColor(new Color(0x20, 0x20, 0x20));
        g.fillRect(0, 0, getWidth(), getHeight());
        int top = 18;
        g.setColor(Color.LIGHT_GRAY);
        g.drawString(caption, 6, 13);
        ScanPreview p = preview.get();
        if (p != null) {
            double s = Math.min(getWidth() / (double) p.steps(), (getHeight() - top) / (double) p.rows());
            int w = (int) (p.steps() * s), h = (int) (p.rows() * s);
            int x = (getWidth() - w) / 2, y = top + (getHeight() - top - h) / 2;
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
            synchronized (p) {
                BufferedImage img = range ? p.range() : p.texture();
                g.drawImage(img, x, y, w, h, null);
            }
        } else {
            g.drawString("(the preview appears when the scan starts)", 6, top + 16);
        }
        g.dispose();
    }
}
