package org.facefit.ui.view;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Robot;
import java.util.concurrent.TimeUnit;
import javax.swing.JFrame;
import org.facefit.data.EmbeddedData;
import org.facefit.render.Camera;
import org.facefit.render.Ray;
import org.facefit.ui.OnEdt;
import org.joml.Vector3d;
import org.joml.Vector3f;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The mouse wheel over the 3D view, turned by the Robot (real X events): the view zooms, and the point
 * of the target's depth plane under the cursor stays under the cursor, in perspective and orthographic.
 */
@Tag("window")
class ZoomAtCursorWindowTest {
    static final long TIMEOUT_S = 30;
    /** Window pixels are integers; the camera maths is float: agreement to this many pixels. */
    static final double TOL_PIXEL = 0.05;
    /** Notches turned towards the screen (negative: zoom in) and back. */
    static final int[] NOTCHES = {-2, 3};
    /** The cursor, relative to the view's top-left corner, as fractions of its size: off-centre. */
    static final double FX = 0.22, FY = 0.7;

    @Test
    void theWheelZoomsAboutThePointUnderTheCursor() throws Exception {
        Robot robot = new Robot();
        GLView[] view = new GLView[1];
        JFrame[] frame = new JFrame[1];
        EventQueue.invokeAndWait(() -> {
            view[0] = new GLView();
            frame[0] = new JFrame("ZoomAtCursorWindowTest");
            frame[0].add(view[0]);
            frame[0].setSize(480, 400);
            frame[0].setVisible(true);
            view[0].setMesh(EmbeddedData.genericHead());
        });
        try {
            assertTrue(view[0].diagnostics().firstPaint().await(TIMEOUT_S, TimeUnit.SECONDS), "never drew");
            for (boolean ortho : new boolean[] {false, true}) {
                EventQueue.invokeAndWait(() -> view[0].setOrthographic(ortho));
                for (int notches : NOTCHES) {
                    int x = OnEdt.call(() -> (int) (view[0].getWidth() * FX)), y = OnEdt.call(() -> (int) (view[0].getHeight() * FY));
                    Point screen = OnEdt.call(() -> view[0].getLocationOnScreen());
                    Camera before = OnEdt.call(() -> new Camera(view[0].camera()));
                    int w = OnEdt.call(view[0]::getWidth), h = OnEdt.call(view[0]::getHeight);
                    Vector3d p = pointOnTargetPlane(before, x, y, w, h);
                    robot.mouseMove(screen.x + x, screen.y + y);
                    robot.waitForIdle();
                    robot.mouseWheel(notches);
                    long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
                    while (OnEdt.call(() -> view[0].camera().distance()) == before.distance()) {
                        assertTrue(System.nanoTime() < end, "the wheel did not zoom");
                        robot.waitForIdle();
                    }
                    robot.waitForIdle();
                    Camera after = OnEdt.call(() -> new Camera(view[0].camera()));
                    String what = (ortho ? "orthographic" : "perspective") + ", " + notches + " notches";
                    assertEquals(notches < 0, after.distance() < before.distance(), what + ": towards the screen comes closer");
                    Vector3f seen = after.project(p.x, p.y, p.z, w, h, new Vector3f());
                    assertEquals(x, seen.x, TOL_PIXEL, what + ": the point under the cursor stays (x)");
                    assertEquals(y, seen.y, TOL_PIXEL, what + ": the point under the cursor stays (y)");
                }
            }
        } finally {
            EventQueue.invokeAndWait(frame[0]::dispose);
        }
    }

    private static Vector3d pointOnTargetPlane(Camera c, double x, double y, int w, int h) {
        Ray r = c.unproject(x, y, w, h);
        Vector3d o = new Vector3d(r.origin()), d = new Vector3d(r.direction());
        Vector3d n = c.backward(new Vector3d()), t = c.target(new Vector3d());
        return o.fma(new Vector3d(t).sub(o).dot(n) / d.dot(n), d);
    }
}
