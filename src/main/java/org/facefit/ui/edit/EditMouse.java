package org.facefit.ui.edit;

import java.awt.EventQueue;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import javax.swing.SwingUtilities;
import org.facefit.ui.view.GLView;

/**
 * Feeds AWT mouse events of a surface (the 3D view or the texture panel) to the controller's current
 * state. Drag events are coalesced: a move is handled once the event queue has nothing newer, so a
 * slow drag step (deform + re-flatten + remap) never falls behind the mouse.
 */
public final class EditMouse extends MouseAdapter {
    /** Converts component pixels to the state's coordinates (identity for the 3D view). */
    interface Coordinates {
        double[] convert(MouseEvent e);
    }

    private final EditController controller;
    private final boolean texture;
    private final Coordinates coords;
    private final Runnable afterMove;
    private MouseEvent pendingMove;
    private boolean moveScheduled;
    private boolean pressed;
    private int moves;
    private long moveNanos;
    /** A press (x, y, clicks, modifiers) that came while the controller was busy, and its release if it came too. */
    private double[] deferred, deferredRelease;

    EditMouse(EditController controller, boolean texture, Coordinates coords) {
        this(controller, texture, coords, () -> { });
    }

    /** {@code afterMove}: runs after each handled move (the 3D view draws at once, see GLView.renderNow). */
    EditMouse(EditController controller, boolean texture, Coordinates coords, Runnable afterMove) {
        this.afterMove = afterMove;
        this.controller = controller;
        this.texture = texture;
        this.coords = coords;
    }

    private EditState state() {
        return texture ? controller.textureState() : controller.viewState();
    }

    @Override
    public void mousePressed(MouseEvent e) {
        if (!SwingUtilities.isLeftMouseButton(e)) return;
        if (!texture && controller.mode() == EditMode.VIEW) return;
        double[] p = coords.convert(e);
        if (controller.isBusy()) {
            // Slow work from the last release (a 51k head's untangle: seconds): stop it, then press.
            if (controller.stopBackground(this::replay)) {
                deferred = new double[] {p[0], p[1], e.getClickCount(), e.getModifiersEx()};
                deferredRelease = null;
            }
            return;
        }
        deferred = deferredRelease = null; // one that another surface's press superseded is dropped
        pressed = true;
        state().pressMouse(p[0], p[1], e.getClickCount(), e.getModifiersEx());
    }

    /** After the background work stopped: the press that stopped it, and its release if it is over. */
    private void replay() {
        double[] p = deferred, r = deferredRelease;
        deferred = deferredRelease = null;
        if (p == null || controller.isBusy()) return;
        pressed = true;
        state().pressMouse(p[0], p[1], (int) p[2], (int) p[3]);
        if (r != null) {
            pressed = false;
            state().releaseMouse(r[0], r[1], (int) r[2]);
            controller.settleIfNeeded();
        }
    }

    @Override
    public void mouseDragged(MouseEvent e) {
        if (!pressed) return;
        pendingMove = e;
        if (moveScheduled) return;
        moveScheduled = true;
        EventQueue.invokeLater(this::flushMove);
    }

    private void flushMove() {
        moveScheduled = false;
        MouseEvent e = pendingMove;
        pendingMove = null;
        if (e == null || !pressed) return;
        long t0 = System.nanoTime();
        double[] p = coords.convert(e);
        state().moveMouse(p[0], p[1], e.getModifiersEx());
        moveNanos += System.nanoTime() - t0;
        moves++;
        afterMove.run();
    }

    @Override
    public void mouseReleased(MouseEvent e) {
        if (!SwingUtilities.isLeftMouseButton(e)) return;
        if (deferred != null) {
            double[] p = coords.convert(e);
            deferredRelease = new double[] {p[0], p[1], e.getModifiersEx()};
            return;
        }
        if (!pressed) return;
        flushMove();
        pressed = false;
        double[] p = coords.convert(e);
        state().releaseMouse(p[0], p[1], e.getModifiersEx());
        controller.settleIfNeeded();
    }

    @Override
    public void mouseMoved(MouseEvent e) {
        if (!texture && !pressed) controller.hoverAt(e.getX(), e.getY());
    }

    @Override
    public void mouseExited(MouseEvent e) {
        if (!texture && !pressed) controller.setHover(null);
    }

    /** Drag steps handled (tests, frame-rate measurements). */
    public int handledMoves() { return moves; }

    /** Total time spent handling moves (state + model + listeners), nanoseconds. */
    public long moveNanos() { return moveNanos; }
}
