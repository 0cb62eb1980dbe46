package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import javax.imageio.ImageIO;
import org.facefit.curve.CurveFrame;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.mapping.MappingSession;
import org.facefit.template.FeatureTemplate;
import org.facefit.template.MouthTemplate;
import org.facefit.ui.MainWindow;
import org.facefit.ui.MainWindowFixture;
import org.joml.Vector3d;
import org.joml.Vector3f;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * A fast Robot drag in the real window, with the drag steps on the editor's worker thread: the mouse
 * moves every 2 ms (far faster than a drag step), and the button is released at once, while steps are
 * still running or waiting. The result must be the final mouse position's parameters, computed here
 * independently from the linear mouse-to-w rule of {@link DragTemplateState} (the peak moves along the
 * projection of the curve frame's y axis), applied to the session; undo must restore the picture.
 * Screenshots in target/screenshots/ (worker-before.png, worker-after-drag.png, worker-after-undo.png).
 */
@Tag("window")
class DragWorkerWindowTest {
    /** w of the final position vs. the linear rule: round-off of the projection derivative only. */
    static final double TOL_W = 1e-6;
    static final double TOL_PARAMS = 1e-12;
    /** As in EditWindowTest: the picture changed / came back. */
    static final double MIN_MEAN_CHANGE = 3, TOL_UNDO_MEAN_CHANGE = 0.5;
    static final long TIMEOUT_S = 60;
    static final int DRAG_PIXELS = 30, DRAG_STEPS = 30, STEP_DELAY_MS = 2, BOX = 90;
    /** Step used for the screen derivative of the projection (as the state uses). */
    static final double EPS = 1e-3;
    /**
     * Each drag step is made this slow (a listener sleeps on the worker), as on a large head: the mouse
     * then outruns the steps, positions coalesce, and the release comes while a step runs.
     */
    static final int SLOW_STEP_MS = 150;
    /** How long the last step is held at the gate around the final move and the release. */
    static final int HOLD_MS = 400;
    static final Path SHOTS = MainWindowFixture.SHOTS;

    static MainWindow window;
    static Robot robot;

    @BeforeAll
    static void open() throws Exception {
        robot = new Robot();
        window = MainWindowFixture.openMapped(TIMEOUT_S, robot);
    }

    @AfterAll
    static void close() throws Exception {
        MainWindowFixture.close(window);
    }

    @Test
    void aFastDragReleasedWhileStepsRunEndsAtTheFinalMousePositionAndUndoRestoresThePicture() throws Exception {
        EditController c = on(() -> window.editTools().controller());
        String mouth = MappingSession.MOUTH, curve = MouthTemplate.MIDDLE1;
        MappingSession session = ((SessionEditModel) c.model()).session();
        Set<String> stepThreads = ConcurrentHashMap.newKeySet();
        java.util.concurrent.atomic.AtomicInteger steps = new java.util.concurrent.atomic.AtomicInteger();
        // Closed for the last moves: the step running then is held, so the final position must wait as pending.
        AtomicReference<java.util.concurrent.CountDownLatch> gate = new AtomicReference<>();
        MappingSession.Listener slow = stage -> {
            if (stage != MappingSession.Stage.DRAG_STEP) return;
            stepThreads.add(Thread.currentThread().getName());
            steps.incrementAndGet();
            if (!EventQueue.isDispatchThread()) {
                try {
                    Thread.sleep(SLOW_STEP_MS);
                    java.util.concurrent.CountDownLatch g = gate.get();
                    if (g != null) g.await(TIMEOUT_S, TimeUnit.SECONDS);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        session.addListener(slow);
        on(() -> {
            window.editTools().setMode(EditMode.TEMPLATE);
            FeatureTemplate t = c.model().template(mouth);
            Vector3d centre = t.frame().centre(new Vector3d());
            window.view().moveCamera(cam -> cam.target(centre.x, centre.y, centre.z).distance(12 * t.halfWidth()));
            c.selectCurve(mouth, curve);
            return null;
        });
        FeatureTemplate t0 = on(() -> c.model().template(mouth));
        double[] p0 = t0.parameters();
        int iW = t0.parameterNames().indexOf("w_" + curve);
        // The peak and the screen direction of the frame's y axis there (pixels per model unit).
        double[] dir = on(() -> screenYAxis(c, t0.curve(curve)));
        Vector3f grab = on(() -> EditWindowTest.peak(c, t0.curve(curve)));
        Point origin = on(() -> window.view().getLocationOnScreen());
        Rectangle box = new Rectangle(origin.x + (int) grab.x - BOX, origin.y + (int) grab.y - BOX, 2 * BOX, 2 * BOX);
        BufferedImage before = capture(box, "worker-before.png");

        int moves0 = on(() -> window.editTools().viewMouse().handledMoves());
        int x = origin.x + Math.round(grab.x), y = origin.y + Math.round(grab.y);
        robot.mouseMove(x, y);
        robot.waitForIdle();
        Point pressAt = on(() -> window.view().getMousePosition());
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int k = 1; k < DRAG_STEPS; k++) {
            robot.mouseMove(x, y - DRAG_PIXELS * k / DRAG_STEPS);
            robot.delay(STEP_DELAY_MS);
        }
        java.util.concurrent.CountDownLatch held = new java.util.concurrent.CountDownLatch(1);
        gate.set(held);
        robot.delay(HOLD_MS); // the step running now reaches the gate and waits
        robot.mouseMove(x, y - DRAG_PIXELS);
        robot.delay(HOLD_MS); // the final position is handled by the editor: pending behind the held step
        Point releaseAt = on(() -> window.view().getMousePosition());
        boolean pendingAtRelease = on(() -> window.editTools().dragWorker().busy());
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK); // the release waits for the held step…
        robot.delay(HOLD_MS);
        gate.set(null);
        held.countDown(); // …which ends now
        robot.waitForIdle();
        EditWindowTest.awaitNotBusy(c); // then endDrag runs off the event thread
        assertTrue(pendingAtRelease, "a step was running at the release");

        session.removeListener(slow);
        int moves = on(() -> window.editTools().viewMouse().handledMoves()) - moves0;
        assertFalse(on(() -> window.editTools().dragWorker().busy()), "no step runs or waits after the release");
        assertTrue(steps.get() < moves, "mouse positions coalesced: " + steps.get() + " steps for " + moves + " handled moves");
        assertTrue(stepThreads.contains("facefit-drag-step"), "drag steps ran on the worker: " + stepThreads);
        double dx = releaseAt.x - pressAt.x, dy = releaseAt.y - pressAt.y;
        double expected = p0[iW] + (dx * dir[0] + dy * dir[1]) / (dir[0] * dir[0] + dir[1] * dir[1]);
        double[] p1 = on(() -> c.model().template(mouth).parameters());
        assertEquals(expected, p1[iW], TOL_W, "w after release is the final mouse position's (moved " + dx + ", " + dy + " px)");
        assertArrayEquals(p1, session.templateParameters(mouth), TOL_PARAMS, "the session holds the shown parameters");
        assertFalse(session.isDragging(), "the drag ended (endDrag ran)");
        BufferedImage after = capture(box, "worker-after-drag.png");
        double changed = EditWindowTest.meanChange(before, after);
        assertTrue(changed > MIN_MEAN_CHANGE, "the picture changed: mean " + changed);

        on(() -> { window.toFront(); window.requestFocus(); return null; });
        robot.waitForIdle();
        robot.keyPress(KeyEvent.VK_CONTROL);
        robot.keyPress(KeyEvent.VK_Z);
        robot.keyRelease(KeyEvent.VK_Z);
        robot.keyRelease(KeyEvent.VK_CONTROL);
        robot.waitForIdle();
        assertArrayEquals(p0, on(() -> c.model().template(mouth).parameters()), TOL_PARAMS, "Ctrl+Z restored the parameters (one edit per drag)");
        BufferedImage undone = capture(box, "worker-after-undo.png");
        double back = EditWindowTest.meanChange(before, undone);
        assertTrue(back < TOL_UNDO_MEAN_CHANGE, "after undo the picture is back: mean change " + back);
        on(() -> { window.editTools().setMode(EditMode.VIEW); return null; });
    }

    /** Screen pixels per model unit along the curve frame's y axis at the peak (x right, y down). */
    static double[] screenYAxis(EditController c, ParabolicCurve3D cv) {
        CurveFrame f = cv.frame();
        double[] p = new double[3];
        f.toWorld(0, cv.w(), cv.h(), p, 0);
        Vector3d ax = f.yAxis(new Vector3d());
        Vector3f a = c.view().project(p[0], p[1], p[2]);
        Vector3f b = c.view().project(p[0] + EPS * ax.x, p[1] + EPS * ax.y, p[2] + EPS * ax.z);
        return new double[] {(b.x - a.x) / EPS, (b.y - a.y) / EPS};
    }

    static BufferedImage capture(Rectangle r, String name) throws Exception {
        int before = on(() -> window.view().diagnostics().paintCount());
        EventQueue.invokeAndWait(() -> window.view().repaint());
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        while (on(() -> window.view().diagnostics().paintCount()) <= before && System.nanoTime() < end) Thread.sleep(10);
        robot.waitForIdle();
        robot.delay(150);
        BufferedImage img = robot.createScreenCapture(r);
        ImageIO.write(img, "png", SHOTS.resolve(name).toFile());
        return img;
    }

    static <T> T on(Callable<T> c) throws Exception {
        return EditWindowTest.on(c);
    }
}
