package org.facefit.ui.edit;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.AffineTransform;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import org.facefit.correspond.Correspondence;
import org.facefit.ui.view.GLView;

/**
 * The texture with its feature points (Java2D). Wheel zooms about the cursor, right- or middle-drag pans,
 * double-right-click fits; left clicks go to the controller's texture state in texture pixels
 * (sub-pixel: the image pixel (i, j) covers [i, i+1) × [j, j+1)).
 */
public final class TexturePanel extends JComponent {
    /** Each wheel notch zooms by this factor. */
    static final double ZOOM_PER_NOTCH = 1.2;
    static final double MIN_SCALE = 0.05, MAX_SCALE = 64;
    static final int MARKER_RADIUS = 5;
    private final EditController controller;
    private BufferedImage image;
    private double scale = 1, tx, ty;
    private boolean fitted;
    private int panX, panY;
    private Runnable afterTextureMove;

    /** Runs after each texture-point drag step (asks the 3D view for a frame, GLView.requestFrame). */
    public void setAfterMove(Runnable r) { afterTextureMove = r; }

    public TexturePanel(EditController controller) {
        this.controller = controller;
        setPreferredSize(new Dimension(360, 360));
        setOpaque(true);
        EditMouse edit = new EditMouse(controller, true, e -> {
            Point2D p = toTexture(e.getX(), e.getY());
            return new double[] {p.getX(), p.getY()};
        }, () -> {
            // Both views follow a texture-point drag at once (paint events starve under drags).
            paintImmediately(0, 0, getWidth(), getHeight());
            if (afterTextureMove != null) afterTextureMove.run();
        });
        addMouseListener(edit);
        addMouseMotionListener(edit);
        MouseAdapter nav = new MouseAdapter() {
            @Override public void mousePressed(MouseEvent e) {
                panX = e.getX();
                panY = e.getY();
                if (e.getClickCount() == 2 && !SwingUtilities.isLeftMouseButton(e)) fit();
            }

            @Override public void mouseDragged(MouseEvent e) {
                if (SwingUtilities.isLeftMouseButton(e)) return;
                tx += e.getX() - panX;
                ty += e.getY() - panY;
                panX = e.getX();
                panY = e.getY();
                repaint();
            }

            @Override public void mouseWheelMoved(MouseWheelEvent e) {
                zoomAbout(e.getX(), e.getY(), Math.pow(ZOOM_PER_NOTCH, -e.getPreciseWheelRotation()));
            }
        };
        addMouseListener(nav);
        addMouseMotionListener(nav);
        addMouseWheelListener(nav);
        controller.addListener(this::repaint);
    }

    public void setImage(BufferedImage img) {
        image = img;
        fitted = false;
        repaint();
    }

    public BufferedImage image() { return image; }
    public double scale() { return scale; }

    /** Texture pixels of a component point. */
    public Point2D toTexture(double x, double y) {
        return new Point2D.Double((x - tx) / scale, (y - ty) / scale);
    }

    /** Component point of a texture position. */
    public Point2D toComponent(double x, double y) {
        return new Point2D.Double(x * scale + tx, y * scale + ty);
    }

    /** Multiplies the zoom by {@code factor}, keeping the texture point under (x, y) in place. */
    public void zoomAbout(double x, double y, double factor) {
        double s = Math.max(MIN_SCALE, Math.min(MAX_SCALE, scale * factor));
        Point2D p = toTexture(x, y);
        scale = s;
        tx = x - p.getX() * s;
        ty = y - p.getY() * s;
        updatePickRadius();
        repaint();
    }

    /** Moves the texture by (dx, dy) component pixels. */
    public void panBy(double dx, double dy) {
        tx += dx;
        ty += dy;
        repaint();
    }

    /** The whole texture, centred. */
    public void fit() {
        if (image == null || getWidth() == 0) return;
        scale = Math.min((double) getWidth() / image.getWidth(), (double) getHeight() / image.getHeight());
        tx = (getWidth() - image.getWidth() * scale) / 2;
        ty = (getHeight() - image.getHeight() * scale) / 2;
        fitted = true;
        updatePickRadius();
        repaint();
    }

    private void updatePickRadius() {
        controller.setTexturePickRadius(EditController.POINT_PICK_RADIUS / scale);
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        g.setColor(new Color(0x202226));
        g.fillRect(0, 0, getWidth(), getHeight());
        if (image == null) {
            g.dispose();
            return;
        }
        if (!fitted) fit();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION,
                scale >= 2 ? RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR : RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(image, new AffineTransform(scale, 0, 0, scale, tx, ty), null);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setFont(getFont() != null ? getFont().deriveFont(Font.BOLD, 10f) : new Font(Font.SANS_SERIF, Font.BOLD, 10));
        for (Correspondence c : controller.model().correspondences().all()) {
            Point2D p = toComponent(c.texture().x(), c.texture().y());
            boolean sel = c.id() == controller.selectedId();
            int r = sel ? MARKER_RADIUS + 2 : MARKER_RADIUS;
            Ellipse2D disc = new Ellipse2D.Double(p.getX() - r, p.getY() - r, 2 * r, 2 * r);
            g.setColor(new Color(sel ? Palette.SELECTED : Palette.of(c.id())));
            g.fill(disc);
            g.setColor(Color.BLACK);
            g.setStroke(new BasicStroke(1f));
            g.draw(disc);
            g.setColor(Color.WHITE);
            g.drawString(Integer.toString(c.id()), (float) (p.getX() + r + 1), (float) (p.getY() - r));
        }
        if (controller.pending() != null) {
            g.setColor(new Color(Palette.PENDING));
            g.drawString("Click the texture point for the new mesh point (Esc cancels)", 8, getHeight() - 8);
        }
        g.dispose();
    }
}
