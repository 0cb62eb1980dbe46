package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.facefit.ui.OnEdt;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.mapping.MappingSession;
import org.facefit.template.FeatureTemplate;
import org.facefit.ui.MainWindow;
import org.facefit.ui.MainWindowFixture;
import org.joml.Vector3d;
import org.joml.Vector3f;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The editor in the real main window under Xvfb: Template mode, a Robot drag of a mouth curve, then
 * Ctrl+Z. Checks the parameter, the rendered pixels, and that undo brings both back. Screenshots in
 * target/screenshots/ (edit-before.png, edit-after-drag.png, edit-after-undo.png).
 */
@Tag("window")
@org.junit.jupiter.api.TestMethodOrder(org.junit.jupiter.api.MethodOrderer.OrderAnnotation.class)
class EditWindowTest {
    /** Mean per-pixel change (|ΔR|+|ΔG|+|ΔB|, 0..765) over the mouth box that counts as "the picture changed". */
    static final double MIN_MEAN_CHANGE = 3;
    /**
     * After undo the picture is the one before the drag: mean change over the mouth box below this
     * (the UVs come back to 1e-8; the overlay is redrawn at the same place, so only round-off remains).
     */
    static final double TOL_UNDO_MEAN_CHANGE = 0.5;
    static final double TOL_PARAMS = 1e-12;
    static final long TIMEOUT_S = 60;
    /** Drag: this many pixels up in this many steps. */
    static final int DRAG_PIXELS = 24, DRAG_STEPS = 12;
    /** Half-size of the box around the mouth that is compared (pixels). */
    static final int BOX = 90;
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
    @org.junit.jupiter.api.Order(1)
    void draggingAMouthCurveChangesTheParameterAndThePictureAndUndoRestoresBoth() throws Exception {
        EditController c = on(() -> window.editTools().controller());
        String mouth = MappingSession.MOUTH;
        // Template mode, close up on the mouth.
        on(() -> {
            window.editTools().setMode(EditMode.TEMPLATE);
            FeatureTemplate t = c.model().template(mouth);
            Vector3d centre = t.frame().centre(new Vector3d());
            window.view().moveCamera(cam -> cam.target(centre.x, centre.y, centre.z).distance(12 * t.halfWidth()));
            return null;
        });
        FeatureTemplate t0 = on(() -> c.model().template(mouth));
        String curve = MouthTemplate_MIDDLE1;
        Vector3f peak = on(() -> peak(c, t0.curve(curve)));
        EditController.CurveHit hit = on(() -> c.curveAt(peak.x, peak.y));
        assertNotNull(hit, "the peak of " + curve + " is on a curve");
        String name = hit.curve();
        Vector3f grab = on(() -> {
            c.selectCurve(mouth, name); // the highlight is then the same before, after and after undo
            zoomTextureOnFace(window.editTools().texturePanel(), c);
            return peak(c, t0.curve(name));
        });
        Point origin = on(() -> window.view().getLocationOnScreen());
        Rectangle box = new Rectangle(origin.x + (int) grab.x - BOX, origin.y + (int) grab.y - BOX, 2 * BOX, 2 * BOX);
        BufferedImage before = capture(box, "edit-before.png");
        double[] p0 = t0.parameters();
        boolean couldUndo = on(() -> window.document().canUndo());

        int x = origin.x + Math.round(grab.x), y = origin.y + Math.round(grab.y);
        robot.mouseMove(x, y);
        robot.waitForIdle();
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int k = 1; k <= DRAG_STEPS; k++) {
            robot.mouseMove(x, y - DRAG_PIXELS * k / DRAG_STEPS);
            robot.delay(20);
        }
        robot.waitForIdle();
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        awaitNotBusy(c); // the release ends the drag off the event thread (refactor + untangle)

        FeatureTemplate t1 = on(() -> c.model().template(mouth));
        assertTrue(t1.curve(name).w() > t0.curve(name).w(), "the drag up raised w of " + name + ": " + t0.curve(name).w() + " → " + t1.curve(name).w());
        assertTrue(on(() -> window.document().canUndo()) && !couldUndo, "the drag is one undoable edit in the document");
        BufferedImage after = capture(box, "edit-after-drag.png");
        captureWindow("edit-mouth-drag.png");
        double changed = meanChange(before, after);
        assertTrue(changed > MIN_MEAN_CHANGE, "the picture changed: mean " + changed);

        on(() -> { window.toFront(); window.requestFocus(); return null; });
        robot.waitForIdle();
        robot.keyPress(KeyEvent.VK_CONTROL);
        robot.keyPress(KeyEvent.VK_Z);
        robot.keyRelease(KeyEvent.VK_Z);
        robot.keyRelease(KeyEvent.VK_CONTROL);
        robot.waitForIdle();
        assertArrayEquals(p0, on(() -> c.model().template(mouth).parameters()), TOL_PARAMS, "Ctrl+Z restored the parameters");
        BufferedImage undone = capture(box, "edit-after-undo.png");
        double back = meanChange(before, undone);
        assertTrue(back < TOL_UNDO_MEAN_CHANGE, "after undo the picture is back: mean change " + back);
        assertEquals(0, on(() -> window.document().canUndo() ? 1 : 0), "nothing left to undo");
    }

    @Test
    @org.junit.jupiter.api.Order(2)
    void clickingTheHeadThenThePhotoAddsACorrespondenceAndCtrlZRemovesIt() throws Exception {
        EditController c = on(() -> window.editTools().controller());
        int n0 = on(() -> c.model().correspondences().size());
        int next = on(() -> c.model().correspondences().nextId());
        on(() -> {
            window.editTools().setMode(EditMode.POINTS);
            c.setActiveContour(null);
            window.view().fit();
            return null;
        });
        settle();
        // A cheek point: left of the nose, below the eye.
        Point o = on(() -> window.view().getLocationOnScreen());
        int vx = on(() -> (int) (window.view().getWidth() * 0.42)), vy = on(() -> (int) (window.view().getHeight() * 0.55));
        assertEquals(-1, (int) on(() -> c.meshPointAt(vx, vy)), "no feature point under the click");
        click(o.x + vx, o.y + vy);
        assertNotNull(on(c::pending), "the click on the head placed a pending mesh point");
        TexturePanel tp = on(() -> window.editTools().texturePanel());
        Point to = on(tp::getLocationOnScreen);
        // the photo where the map already sends the clicked head point (EditFixture.mappedTexturePoint:
        // an arbitrary spot folds the map so that each remap takes seconds on the event thread)
        java.awt.geom.Point2D at = on(() -> {
            org.facefit.correspond.TexturePoint m = EditFixture.mappedTexturePoint(c.model(), c.pending());
            return tp.toComponent(m.x(), m.y());
        });
        int tx = (int) Math.round(at.getX()), ty = (int) Math.round(at.getY());
        assertTrue(on(() -> tx >= 0 && ty >= 0 && tx < tp.getWidth() && ty < tp.getHeight()), "the mapped point is in the texture panel: " + at);
        java.awt.geom.Point2D expected = on(() -> tp.toTexture(tx, ty));
        click(to.x + tx, to.y + ty);
        assertEquals(n0 + 1, (int) on(() -> c.model().correspondences().size()), "a correspondence was added");
        org.facefit.correspond.Correspondence added = on(() -> c.model().correspondences().byId(next));
        assertEquals(expected.getX(), added.texture().x(), 1e-9, "its texture end is where the photo was clicked");
        assertEquals(expected.getY(), added.texture().y(), 1e-9);
        assertEquals(next, (int) on(c::selectedId));
        captureWindow("edit-points.png");

        on(() -> { window.toFront(); window.requestFocus(); return null; });
        robot.waitForIdle();
        robot.keyPress(KeyEvent.VK_CONTROL);
        robot.keyPress(KeyEvent.VK_Z);
        robot.keyRelease(KeyEvent.VK_Z);
        robot.keyRelease(KeyEvent.VK_CONTROL);
        robot.waitForIdle();
        assertEquals(n0, (int) on(() -> c.model().correspondences().size()), "Ctrl+Z removed it");
        on(() -> { window.editTools().setMode(EditMode.VIEW); return null; });
    }

    /** Longest wait for the end of a drag in the background (endDrag: refactor, M, untangle) before a test gives up. */
    static final long MAX_SETTLE_MS = 60_000;

    /** Waits until the controller's background work (the end of a drag) is done; fails after {@link #MAX_SETTLE_MS}. */
    static void awaitNotBusy(EditController c) throws Exception {
        long end = System.currentTimeMillis() + MAX_SETTLE_MS;
        while (on(c::isBusy)) {
            if (System.currentTimeMillis() > end) throw new AssertionError("the end of the drag did not finish within " + MAX_SETTLE_MS + " ms");
            Thread.sleep(20);
        }
        on(() -> null); // and the events its end queued
    }

    static void click(int x, int y) {
        robot.mouseMove(x, y);
        robot.waitForIdle();
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    static final String MouthTemplate_MIDDLE1 = org.facefit.template.MouthTemplate.MIDDLE1;

    /** The texture panel zoomed ×3 about the mean of the texture points (the face). */
    static void zoomTextureOnFace(TexturePanel tp, EditController c) {
        double sx = 0, sy = 0;
        int n = 0;
        for (org.facefit.correspond.Correspondence k : c.model().correspondences().all()) {
            sx += k.texture().x();
            sy += k.texture().y();
            n++;
        }
        tp.fit();
        java.awt.geom.Point2D p = tp.toComponent(sx / n, sy / n);
        tp.zoomAbout(p.getX(), p.getY(), 3);
        // Bring the face to the panel's centre.
        java.awt.geom.Point2D q = tp.toComponent(sx / n, sy / n);
        tp.panBy(tp.getWidth() / 2.0 - q.getX(), tp.getHeight() / 2.0 - q.getY());
    }

    static Vector3f peak(EditController c, ParabolicCurve3D cv) {
        double[] p = new double[3];
        cv.frame().toWorld(0, cv.w(), cv.h(), p, 0);
        return c.view().project(p[0], p[1], p[2]);
    }

    /** Repaints, waits for the frame, captures {@code r} (screen pixels) and saves it. */
    static BufferedImage capture(Rectangle r, String name) throws Exception {
        settle();
        BufferedImage img = robot.createScreenCapture(r);
        ImageIO.write(img, "png", SHOTS.resolve(name).toFile());
        return img;
    }

    static void captureWindow(String name) throws Exception {
        settle();
        ImageIO.write(robot.createScreenCapture(on(window::getBounds)), "png", SHOTS.resolve(name).toFile());
    }

    static void settle() throws Exception {
        int before = on(() -> window.view().diagnostics().paintCount());
        EventQueue.invokeAndWait(() -> window.view().repaint());
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        while (on(() -> window.view().diagnostics().paintCount()) <= before && System.nanoTime() < end) Thread.sleep(10);
        robot.waitForIdle();
        robot.delay(150);
    }

    static double meanChange(BufferedImage a, BufferedImage b) {
        long sum = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y), q = b.getRGB(x, y);
                sum += Math.abs(((p >> 16) & 255) - ((q >> 16) & 255)) + Math.abs(((p >> 8) & 255) - ((q >> 8) & 255)) + Math.abs((p & 255) - (q & 255));
            }
        }
        return (double) sum / (a.getWidth() * a.getHeight());
    }

    static <T> T on(Callable<T> c) throws Exception {
        return OnEdt.call(c);
    }
}
