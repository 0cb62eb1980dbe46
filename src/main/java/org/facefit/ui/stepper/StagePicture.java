package org.facefit.ui.stepper;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.util.function.Supplier;
import javax.swing.JComponent;

/**
 * The picture of a teaching stepper's stage: drawn by a {@link Renderer} at the component's size and
 * kept until the stage, the data or the size changes ({@link #refresh()}); a placeholder line while
 * there is nothing to draw. Focusable (a press gives it the focus), so the window's stepper keys have
 * an owner from the start.
 */
public final class StagePicture extends JComponent {
    /** Draws the current stage at the given size, or returns null when there is nothing to show yet. */
    @FunctionalInterface
    public interface Renderer {
        BufferedImage render(int width, int height);
    }

    private final Renderer renderer;
    private final Supplier<String> placeholder;
    private BufferedImage image;

    public StagePicture(Dimension preferred, Renderer renderer, Supplier<String> placeholder) {
        this.renderer = renderer;
        this.placeholder = placeholder;
        setPreferredSize(preferred);
        setMinimumSize(new Dimension(320, 240));
        setFocusable(true);
        addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                requestFocusInWindow();
            }
        });
    }

    /** Drops the kept picture and repaints: call when the stage or its data changed. */
    public void refresh() {
        image = null;
        repaint();
    }

    /** The picture at the current size (at least 200 × 150), or null when there is nothing to show. */
    public BufferedImage image() {
        int w = Math.max(200, getWidth()), h = Math.max(150, getHeight());
        if (image == null || image.getWidth() != w || image.getHeight() != h) image = renderer.render(w, h);
        return image;
    }

    @Override
    protected void paintComponent(Graphics g) {
        BufferedImage img = image();
        if (img == null) {
            g.setColor(getBackground());
            g.fillRect(0, 0, getWidth(), getHeight());
            g.setColor(getForeground());
            g.drawString(placeholder.get(), 20, 30);
            return;
        }
        g.drawImage(img, 0, 0, null);
    }
}
