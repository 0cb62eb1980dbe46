package org.facefit.ui;

import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import javax.swing.SwingUtilities;

/**
 * Mouse control of the view's camera: left-drag orbits, right- or middle-drag pans, the wheel zooms,
 * a double-click resets to the fitted front view.
 */
final class CameraMouse extends MouseAdapter {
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
        int dx = e.getX() - lastX, dy = e.getY() - lastY;
        lastX = e.getX();
        lastY = e.getY();
        int h = view.getHeight();
        view.moveCamera(c -> {
            if (panning) c.pan(dx, dy, h);
            else c.orbit(dx, dy, h);
        });
    }

    @Override
    public void mouseWheelMoved(MouseWheelEvent e) {
        view.moveCamera(c -> c.zoom(e.getPreciseWheelRotation()));
    }

    @Override
    public void mouseClicked(MouseEvent e) {
        if (e.getClickCount() == 2 && SwingUtilities.isLeftMouseButton(e)) view.moveCamera(OrbitCamera::reset);
    }
}
