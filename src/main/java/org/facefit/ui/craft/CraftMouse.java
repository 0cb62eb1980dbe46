package org.facefit.ui.craft;

import java.awt.event.InputEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import javax.swing.SwingUtilities;
import org.facefit.correspond.SurfacePoint;
import org.facefit.craft.CraftFace;
import org.facefit.facespace.ContourCurve;
import org.facefit.render.Camera;
import org.facefit.ui.edit.DepthModifier;
import org.facefit.ui.edit.MeshPicker;
import org.facefit.ui.edit.ViewPort;
import org.facefit.ui.view.GLView;
import org.joml.Vector3d;
import org.joml.Vector3f;

/**
 * The pointer in Craft mode. A left press on a curve handle (within {@link #GRAB_PIXELS}) starts a
 * curve pull, with Shift on any point of the surface a pull anywhere; the drag moves the grabbed point
 * in the plane facing the viewer (pixels × the model size of a pixel at its depth), or, with the
 * depth modifier ({@link DepthModifier}, Ctrl by default) held, the vertical motion moves it towards or
 * away from the viewer; the release ends the gesture. Other drags move the camera.
 */
final class CraftMouse extends MouseAdapter {
    static final double GRAB_PIXELS = 9;
    /** The longest pull, mesh units (the script's limit, 100 mm). */
    static final double MAX_PULL = 1.0;
    private final GLView view;
    private final CraftMode mode;
    private final MeshPicker picker = new MeshPicker();
    private boolean grabbing;
    private int x0, y0;
    private double unitsPerPixel;
    private final Vector3d right = new Vector3d(), up = new Vector3d(), toward = new Vector3d();
    private int moves;

    CraftMouse(GLView view, CraftMode mode) {
        this.view = view;
        this.mode = mode;
    }

    boolean grabbing() { return grabbing; }

    /** Pointer moves handled while pulling (for measurements). */
    int handledMoves() { return moves; }

    private ViewPort port() {
        return new ViewPort(view.camera(), view::getWidth, view::getHeight);
    }

    /** The curve handle nearest to window pixel (x, y) within {@link #GRAB_PIXELS}, nearest to the eye on ties: {curve, index, vertex}. */
    static int[] handleAt(CraftFace face, ViewPort port, double x, double y) {
        double[] p = face.mesh().positions();
        int[] best = null;
        double bestD = GRAB_PIXELS * GRAB_PIXELS, bestZ = Double.POSITIVE_INFINITY;
        for (ContourCurve c : ContourCurve.values()) {
            int[] chain = face.curve(c);
            for (int i = 0; i < chain.length; i++) {
                int v = chain[i];
                Vector3f s = port.project(p[3 * v], p[3 * v + 1], p[3 * v + 2]);
                double d = (s.x - x) * (s.x - x) + (s.y - y) * (s.y - y);
                if (d < bestD - 1e-9 || Math.abs(d - bestD) <= 1e-9 && s.z < bestZ) {
                    bestD = d;
                    bestZ = s.z;
                    best = new int[] {c.ordinal(), i, v};
                }
            }
        }
        return best;
    }

    @Override
    public void mousePressed(MouseEvent e) {
        if (!SwingUtilities.isLeftMouseButton(e) || !mode.isReady() || grabbing) return;
        CraftFace face = mode.face();
        ViewPort port = port();
        int vertex;
        if (e.isShiftDown()) {
            SurfacePoint hit = picker.pick(face.mesh(), port, e.getX(), e.getY());
            if (hit == null) return;
            vertex = hit.nearestVertex(face.mesh());
            if (!mode.beginVertex(vertex)) return;
        } else {
            int[] h = handleAt(face, port, e.getX(), e.getY());
            if (h == null) return;
            vertex = h[2];
            if (!mode.beginCurve(ContourCurve.values()[h[0]], h[1])) return;
        }
        grabbing = true;
        x0 = e.getX();
        y0 = e.getY();
        double[] p = face.mesh().positions();
        Camera cam = view.camera();
        cam.right(right);
        cam.up(up);
        cam.backward(toward);
        // The model size of one pixel at the grabbed point's depth: project a small step along the camera's right.
        double eps = 1e-3 * Math.max(1e-9, cam.distance());
        Vector3f a = port.project(p[3 * vertex], p[3 * vertex + 1], p[3 * vertex + 2]);
        Vector3f b = port.project(p[3 * vertex] + eps * right.x, p[3 * vertex + 1] + eps * right.y, p[3 * vertex + 2] + eps * right.z);
        double px = Math.hypot(b.x - a.x, b.y - a.y);
        unitsPerPixel = px > 0 ? eps / px : port.unitsPerPixel();
        view.scheduler().setInteractive(true);
    }

    @Override
    public void mouseDragged(MouseEvent e) {
        if (!grabbing) return;
        moves++;
        double dx = (e.getX() - x0) * unitsPerPixel, dy = -(e.getY() - y0) * unitsPerPixel;
        Vector3d v = DepthModifier.current().isDown(e.getModifiersEx()) ? toward : up;
        double[] d = {dx * right.x + dy * v.x, dx * right.y + dy * v.y, dx * right.z + dy * v.z};
        double n = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (n > MAX_PULL) for (int i = 0; i < 3; i++) d[i] *= MAX_PULL / n;
        mode.pull(d);
    }

    @Override
    public void mouseReleased(MouseEvent e) {
        if (!grabbing || !SwingUtilities.isLeftMouseButton(e)) return;
        grabbing = false;
        mode.endPull();
        view.scheduler().setInteractive(false);
    }

    @Override
    public void mouseMoved(MouseEvent e) {
        if (grabbing || !mode.isReady()) return;
        int[] h = (e.getModifiersEx() & InputEvent.SHIFT_DOWN_MASK) != 0 ? null : handleAt(mode.face(), port(), e.getX(), e.getY());
        mode.hover(h == null ? -1 : h[2], h == null ? null : ContourCurve.values()[h[0]], h == null ? -1 : h[1]);
    }
}
