package org.facefit.ui.view;

import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import javax.swing.SwingUtilities;

/**
 * Mouse control of the view's camera: left-drag orbits, right- or middle-drag pans, the wheel zooms
 * about the point under the cursor ({@link org.facefit.render.Camera#zoomAt}), a double-click resets to
 * the fitted front view.
 */
final class CameraMouse extends MouseAdapter {
    /** A drag across the whole view height turns the head by this much. */
    static final double RADIANS_PER_HEIGHT = Math.PI;
    /** Each wheel notch changes the distance by this factor. */
    static final double ZOOM_PER_NOTCH = 1.1;
    private final GLView view;
    private int lastX, lastY;
    private boolean panning;

    CameraMouse(GLView view) {
        this.view = view;
    }

    @Override
    public void mousePressed(MouseEvent e) {
        view.requestFocusInWindow();
        lastX = e.getX();
        lastY = e.getY();
        panning = !SwingUtilities.isLeftMouseButton(e) || e.isShiftDown();
    }

    @Override
    public void mouseDragged(MouseEvent e) {
        if (!view.cameraAccepts(e)) {
            lastX = e.getX();
            lastY = e.getY();
            return;
        }
        view.scheduler().setInteractive(true);
        int dx = e.getX() - lastX, dy = e.getY() - lastY;
        lastX = e.getX();
        lastY = e.getY();
        int h = view.getHeight();
        view.moveCamera(c -> {
            if (panning) c.panPixels(dx, dy, h);
            else c.orbit(-dx * RADIANS_PER_HEIGHT / Math.max(1, h), dy * RADIANS_PER_HEIGHT / Math.max(1, h));
        });
    }

    @Override
    public void mouseReleased(MouseEvent e) {
        view.scheduler().setInteractive(false);
    }

    @Override
    public void mouseWheelMoved(MouseWheelEvent e) {
        double f = Math.pow(ZOOM_PER_NOTCH, e.getPreciseWheelRotation());
        view.moveCamera(c -> c.zoomAt(f, e.getX(), e.getY(), view.getWidth(), view.getHeight()));
    }

    @Override
    public void mouseClicked(MouseEvent e) {
        if (e.getClickCount() == 2 && SwingUtilities.isLeftMouseButton(e) && view.cameraAccepts(e)) view.fit();
    }
}
