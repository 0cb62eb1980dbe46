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
 * The texture with its feature points (Java2D), the surface of the {@link TextureWorkspace}. Wheel zooms
 * about the cursor, right- or middle-drag pans, {@link #fit()} shows the whole texture and
 * {@link #actualSize()} one texture pixel per screen pixel; left clicks go to the controller's texture
 * state in texture pixels (sub-pixel: the image pixel (i, j) covers [i, i+1) × [j, j+1)). Markers grow
 * with the zoom between {@link #MIN_MARKER} and {@link #MAX_MARKER} pixels; their numbers may be hidden;
 * a loupe in the corner magnifies the selected point's neighbourhood ({@link TextureLoupe}). Points that
 * still sit where a suggestion put them are dashed rings ({@link SuggestedMarker}, {@link SuggestionMarks}). With the
 * Point set tool ({@link PointSetState}) the selection, its anchors and the band are drawn too.
 */
public final class TexturePanel extends JComponent {
    /** Each wheel notch zooms by this factor. */
    static final double ZOOM_PER_NOTCH = 1.2;
    static final double MIN_SCALE = 0.05, MAX_SCALE = 64;
    /** {@link #fitPoints()} leaves this fraction of the points' extent free on each side. */
    static final double FACE_MARGIN = 0.35;
    /** Marker radius in texture pixels, kept between {@link #MIN_MARKER} and {@link #MAX_MARKER} screen pixels. */
    static final double MARKER_TEXELS = 1.2;
    static final double MIN_MARKER = 2.5, MAX_MARKER = 6;
    private final EditController controller;
    private BufferedImage image;
    private double scale = 1, tx, ty;
    private boolean fitted;
    private int panX, panY;
    private Runnable afterTextureMove;
    private boolean labels = true, loupe = true;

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
        setToolTipText("");
    }

    /** Over a suggested point (the nearest marker under the mouse): says so ({@link SuggestedMarker#TOOLTIP}); elsewhere none. */
    @Override
    public String getToolTipText(MouseEvent e) {
        double best = markerRadius() + 2;
        Correspondence near = null;
        for (Correspondence c : controller.model().correspondences().all()) {
            double d = toComponent(c.texture().x(), c.texture().y()).distance(e.getX(), e.getY());
            if (d <= best) {
                best = d;
                near = c;
            }
        }
        if (near == null || !controller.suggestions().isSuggested(near)) return null;
        return (near.name() != null ? near.name() : "point " + near.id()) + ": " + SuggestedMarker.TOOLTIP;
    }

    public void setImage(BufferedImage img) {
        image = img;
        fitted = false;
        repaint();
    }

    public BufferedImage image() { return image; }

    /** Shows or hides the points' numbers. */
    public void setLabels(boolean on) { labels = on; repaint(); }
    public boolean labels() { return labels; }

    /** Shows or hides the loupe over the selected point. */
    public void setLoupe(boolean on) { loupe = on; repaint(); }
    public boolean loupe() { return loupe; }

    /** Marker radius on screen at the current zoom. */
    double markerRadius() { return Math.max(MIN_MARKER, Math.min(MAX_MARKER, MARKER_TEXELS * scale)); }

    /** One texture pixel per screen pixel, about the selected point (else the panel's centre). */
    public void actualSize() {
        if (image == null) return;
        int id = controller.selectedId();
        var points = controller.model().correspondences();
        Point2D c = id >= 0 && points.contains(id)
                ? toComponent(points.byId(id).texture().x(), points.byId(id).texture().y())
                : new Point2D.Double(getWidth() / 2.0, getHeight() / 2.0);
        Point2D t = toTexture(c.getX(), c.getY());
        scale = 1;
        fitted = true;
        tx = getWidth() / 2.0 - t.getX();
        ty = getHeight() / 2.0 - t.getY();
        updatePickRadius();
        repaint();
    }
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

    /** The texture points' bounding box with a margin of {@link #FACE_MARGIN} of its size, centred (the whole texture without points). */
    public void fitPoints() {
        var all = controller.model().correspondences().all();
        if (image == null || getWidth() == 0) return;
        if (all.size() < 2) { fit(); return; }
        double x0 = Double.POSITIVE_INFINITY, y0 = x0, x1 = Double.NEGATIVE_INFINITY, y1 = x1;
        for (Correspondence c : all) {
            x0 = Math.min(x0, c.texture().x());
            x1 = Math.max(x1, c.texture().x());
            y0 = Math.min(y0, c.texture().y());
            y1 = Math.max(y1, c.texture().y());
        }
        double w = Math.max(1, x1 - x0) * (1 + 2 * FACE_MARGIN), h = Math.max(1, y1 - y0) * (1 + 2 * FACE_MARGIN);
        scale = Math.max(MIN_SCALE, Math.min(MAX_SCALE, Math.min(getWidth() / w, getHeight() / h)));
        tx = getWidth() / 2.0 - (x0 + x1) / 2 * scale;
        ty = getHeight() / 2.0 - (y0 + y1) / 2 * scale;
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
        if (!fitted) fitPoints();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION,
                scale >= 2 ? RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR : RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(image, new AffineTransform(scale, 0, 0, scale, tx, ty), null);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setFont(getFont() != null ? getFont().deriveFont(Font.BOLD, 10f) : new Font(Font.SANS_SERIF, Font.BOLD, 10));
        PointSetState set = controller.textureState() instanceof PointSetState s ? s : null;
        java.util.Set<Integer> inSet = set == null ? java.util.Set.of() : set.selected();
        double r0 = markerRadius();
        SuggestionMarks marks = controller.suggestions();
        int suggested = 0;
        for (Correspondence c : controller.model().correspondences().all()) {
            Point2D p = toComponent(c.texture().x(), c.texture().y());
            boolean sel = c.id() == controller.selectedId();
            double r = sel ? r0 + 2 : r0;
            Ellipse2D disc = new Ellipse2D.Double(p.getX() - r, p.getY() - r, 2 * r, 2 * r);
            if (marks.isSuggested(c)) {
                SuggestedMarker.paint(g, p, r, new Color(sel ? Palette.SELECTED : Palette.of(c.id())));
                suggested++;
            } else {
                g.setColor(new Color(sel ? Palette.SELECTED : Palette.of(c.id())));
                g.fill(disc);
                g.setColor(Color.BLACK);
                g.setStroke(new BasicStroke(1f));
                g.draw(disc);
            }
            if (inSet.contains(c.id())) {
                g.setColor(new Color(Palette.SELECTED));
                double q = r + 2.5;
                g.draw(new Ellipse2D.Double(p.getX() - q, p.getY() - q, 2 * q, 2 * q));
            }
            if (labels) {
                g.setColor(Color.WHITE);
                g.drawString(Integer.toString(c.id()), (float) (p.getX() + r + 1), (float) (p.getY() - r));
            }
        }
        if (suggested > 0) SuggestedMarker.legend(g, suggested);
        if (set != null) PointSetOverlay.paint(g, set, this);
        if (loupe) TextureLoupe.paint(g, this, controller);
        if (controller.pending() != null) {
            g.setColor(new Color(Palette.PENDING));
            g.drawString("Click the texture point for the new mesh point (Esc cancels)", 8, getHeight() - 8);
        }
        g.dispose();
    }
}
