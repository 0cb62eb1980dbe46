package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.image.BufferedImage;
import java.util.Random;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import javax.imageio.ImageIO;
import org.facefit.facespace.ReferenceModel;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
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
 * A template drag while a painting is shown in the main view (Xvfb, OpenGL): the drag runs on the head's mapping, and
 * the frames drawn during it — read back while a drag step is held on the worker, after an earlier step was handed to
 * the renderer — still show the painting, not the head; the status bar says the painting stays.
 */
@Tag("window")
class PaintedDragWindowTest {
    static final long TIMEOUT_S = 60;
    /** Largest share of the view's pixels the drag may change: the template curve overlays, drawn over the painting. */
    static final double MAX_OVERLAY_SHARE = 0.03;
    /** A pixel counts as changed when a channel moves by more than this (0–255). */
    static final int TOL_CHANNEL = 8;
    static final int DRAG_PIXELS = 24, DRAG_STEPS = 12, STEP_DELAY_MS = 15;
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
    void theDragKeepsThePaintingShown() throws Exception {
        EditController c = on(() -> window.editTools().controller());
        MappingSession session = ((SessionEditModel) c.model()).session();
        Mesh face = ReferenceModel.embedded().mesh().copy();
        BufferedImage noise = new BufferedImage(64, 48, BufferedImage.TYPE_INT_RGB);
        Random r = new Random(5);
        for (int y = 0; y < noise.getHeight(); y++) for (int x = 0; x < noise.getWidth(); x++) noise.setRGB(x, y, r.nextInt(1 << 24));
        String mouth = MappingSession.MOUTH, curve = MouthTemplate.MIDDLE1;
        on(() -> {
            window.headView().showPainted(face, noise);
            window.editTools().setMode(EditMode.TEMPLATE);
            FeatureTemplate t = c.model().template(mouth);
            Vector3d centre = t.frame().centre(new Vector3d());
            window.view().moveCamera(cam -> cam.target(centre.x, centre.y, centre.z).distance(12 * t.halfWidth()));
            c.selectCurve(mouth, curve);
            return null;
        });
        BufferedImage painted = on(() -> window.view().snapshot());

        // From the second drag step on, the worker waits at this gate: the first step's frames were handed over by then.
        AtomicInteger steps = new AtomicInteger();
        CountDownLatch gate = new CountDownLatch(1), held = new CountDownLatch(1);
        MappingSession.Listener hold = stage -> {
            if (stage != MappingSession.Stage.DRAG_STEP || EventQueue.isDispatchThread() || steps.incrementAndGet() < 2) return;
            held.countDown();
            try {
                gate.await(TIMEOUT_S, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        };
        session.addListener(hold);
        Vector3f grab = on(() -> EditWindowTest.peak(c, c.model().template(mouth).curve(curve)));
        Point origin = on(() -> window.view().getLocationOnScreen());
        int x = origin.x + Math.round(grab.x), y = origin.y + Math.round(grab.y);
        robot.mouseMove(x, y);
        robot.waitForIdle();
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        BufferedImage during;
        try {
            for (int k = 1; k <= DRAG_STEPS && held.getCount() > 0; k++) {
                robot.mouseMove(x, y - DRAG_PIXELS * k / DRAG_STEPS);
                robot.delay(STEP_DELAY_MS);
            }
            assertTrue(held.await(TIMEOUT_S, TimeUnit.SECONDS), "the drag never reached its second step");
            during = on(() -> window.view().snapshot());
            assertTrue(on(() -> ((javax.swing.JLabel) MainWindowFixture.find(window.getContentPane(), "status.message")).getText()
                    .equals(DragFrames.UNDER_PAINTING)), "the status bar says the painting stays");
        } finally {
            gate.countDown();
            robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
            robot.waitForIdle();
            session.removeListener(hold);
        }
        EditWindowTest.awaitNotBusy(c);
        ImageIO.write(during, "png", MainWindowFixture.SHOTS.resolve("painted-drag-during.png").toFile());
        double changed = share(painted, during);
        assertTrue(changed <= MAX_OVERLAY_SHARE, "the drag changed " + changed + " of the view: the head was drawn over the painting"
                + " (target/screenshots/painted-drag-during.png)");
        assertTrue(on(() -> window.headView().showsPainting()), "the painting is still shown after the drag");
        assertSame(face, on(() -> window.view().mesh()), "the view shows the painted face");
        on(() -> {
            window.editTools().setMode(EditMode.VIEW);
            window.headView().showHead();
            return null;
        });
    }

    static double share(BufferedImage a, BufferedImage b) {
        int n = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y), q = b.getRGB(x, y), d = 0;
                for (int s = 0; s <= 16; s += 8) d = Math.max(d, Math.abs(((p >> s) & 255) - ((q >> s) & 255)));
                if (d > TOL_CHANNEL) n++;
            }
        }
        return (double) n / (a.getWidth() * a.getHeight());
    }

    static <T> T on(java.util.concurrent.Callable<T> c) throws Exception {
        return EditWindowTest.on(c);
    }
}
