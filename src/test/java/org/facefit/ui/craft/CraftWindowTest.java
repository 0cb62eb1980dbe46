package org.facefit.ui.craft;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import org.facefit.craft.CraftSession;
import org.facefit.craft.CraftState;
import org.facefit.facespace.ContourCurve;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.ui.MainWindow;
import org.facefit.ui.MainWindowFixture;
import org.facefit.ui.OnEdt;
import org.joml.Vector3f;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Craft mode in the real window: the tool bar's Craft button shows the standard face; a Robot presses
 * on the nose curve's handle, drags it up and releases; the mesh must have moved (the grabbed point by
 * about the drag's length, in the plane facing the viewer) and the picture around it changed; the
 * panel's Undo pull restores the face bit for bit, Redo brings the pull back bit for bit; the project
 * keeps the crafted face and gives it back after a save and a read. Screenshots in target/screenshots/
 * (craft-before.png, craft-after-pull.png).
 */
@Tag("window")
class CraftWindowTest {
    static final long TIMEOUT_S = 120;
    static final int DRAG_PIXELS = 40, DRAG_STEPS = 20, STEP_DELAY_MS = 5, BOX = 80;
    /** The nose curve's point the test grabs (its middle). */
    static final ContourCurve CURVE = ContourCurve.NOSE;
    /** The grabbed point must move at least this share of the drag (mesh units per pixel × pixels): the modes rectify it. */
    static final double MIN_SHARE_OF_DRAG = 0.1;
    /** Mean absolute change of the screen box around the handle, grey levels 0–255: the picture changed. */
    static final double MIN_MEAN_CHANGE = 1.0;
    static final Path SHOTS = MainWindowFixture.SHOTS;

    static MainWindow window;
    static Robot robot;
    @TempDir
    static Path dir;

    @BeforeAll
    static void open() throws Exception {
        robot = new Robot();
        window = MainWindowFixture.open(TIMEOUT_S);
    }

    @AfterAll
    static void close() throws Exception {
        MainWindowFixture.close(window);
    }

    static void click(String name) throws Exception {
        OnEdt.call(() -> {
            AbstractButton b = (AbstractButton) MainWindowFixture.find(window.getRootPane(), name);
            assertNotNull(b, "no button " + name);
            assertTrue(b.isEnabled(), name + " is disabled");
            b.doClick();
            return null;
        });
    }

    private static BufferedImage capture(Rectangle box, String file) throws Exception {
        robot.waitForIdle();
        BufferedImage img = robot.createScreenCapture(box);
        ImageIO.write(img, "png", SHOTS.resolve(file).toFile());
        return img;
    }

    private static double meanChange(BufferedImage a, BufferedImage b) {
        double sum = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y), q = b.getRGB(x, y);
                for (int s = 0; s < 24; s += 8) sum += Math.abs((p >> s & 255) - (q >> s & 255));
            }
        }
        return sum / (3.0 * a.getWidth() * a.getHeight());
    }

    @Test
    void pullingACurveHandleInTheWindowMovesTheFaceAndUndoRestoresItExactly() throws Exception {
        click("toolbar.craft");
        CraftMode mode = OnEdt.call(window::craftMode);
        assertTrue(OnEdt.call(mode::isActive));
        mode.loading().get(TIMEOUT_S, TimeUnit.SECONDS);
        // done() runs on the event thread after get() returns: each call below waits behind the events before it.
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        while (!OnEdt.call(mode::isReady)) assertTrue(System.nanoTime() < end, "the face space did not load");
        assertTrue(mode.view().diagnostics().firstPaint().await(TIMEOUT_S, TimeUnit.SECONDS), "the craft view drew no face");
        CraftSession session = OnEdt.call(mode::session);
        double[] standard = OnEdt.call(session::positions);
        int index = session.face().curve(CURVE).length / 2;
        int vertex = session.face().curve(CURVE)[index];
        // The handle's pixel, and that a press there grabs it.
        Vector3f px = OnEdt.call(() -> mode.view().camera().project(standard[3 * vertex], standard[3 * vertex + 1],
                standard[3 * vertex + 2], mode.view().getWidth(), mode.view().getHeight(), new Vector3f()));
        int[] grabbed = OnEdt.call(() -> CraftMouse.handleAt(session.face(), new org.facefit.ui.edit.ViewPort(mode.view().camera(),
                mode.view()::getWidth, mode.view()::getHeight), Math.round(px.x), Math.round(px.y)));
        assertNotNull(grabbed, "no handle at the nose point's pixel");
        Point origin = OnEdt.call(() -> mode.view().getLocationOnScreen());
        int x = origin.x + Math.round(px.x), y = origin.y + Math.round(px.y);
        Rectangle box = new Rectangle(x - BOX, y - BOX - DRAG_PIXELS, 2 * BOX, 2 * BOX + DRAG_PIXELS);
        BufferedImage before = capture(box, "craft-before.png");
        double unitsPerPixel = OnEdt.call(() -> new org.facefit.ui.edit.ViewPort(mode.view().camera(), mode.view()::getWidth,
                mode.view()::getHeight).unitsPerPixel());

        robot.mouseMove(x, y);
        robot.waitForIdle();
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int k = 1; k <= DRAG_STEPS; k++) {
            robot.mouseMove(x, y - DRAG_PIXELS * k / DRAG_STEPS);
            robot.delay(STEP_DELAY_MS);
        }
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        assertFalse(OnEdt.call(session::isPulling), "the release did not end the pull");
        BufferedImage after = capture(box, "craft-after-pull.png");

        double[] pulled = OnEdt.call(session::positions);
        int g = grabbed[2];
        double moved = Math.sqrt(sq(pulled[3 * g] - standard[3 * g]) + sq(pulled[3 * g + 1] - standard[3 * g + 1])
                + sq(pulled[3 * g + 2] - standard[3 * g + 2]));
        assertTrue(moved > MIN_SHARE_OF_DRAG * DRAG_PIXELS * unitsPerPixel, "the grabbed point moved " + moved + " units, the drag was "
                + DRAG_PIXELS * unitsPerPixel);
        assertTrue(pulled[3 * g + 1] > standard[3 * g + 1], "a drag up moves the point up");
        assertEquals(1, OnEdt.call(() -> session.gestures().size()));
        double change = meanChange(before, after);
        assertTrue(change > MIN_MEAN_CHANGE, "the picture around the handle changed by " + change);
        assertTrue(OnEdt.call(() -> window.document().isDirty()));
        CraftState kept = OnEdt.call(() -> window.document().project().craft().orElseThrow());
        assertArrayEquals(pulled, kept.positions());

        click("craft.undo");
        assertArrayEquals(standard, OnEdt.call(session::positions), "undo restores the standard face bit for bit");
        assertTrue(OnEdt.call(() -> window.document().project().craft().isEmpty()));
        click("craft.redo");
        assertArrayEquals(pulled, OnEdt.call(session::positions), "redo brings the pull back bit for bit");

        // The project file keeps the crafted face; reading it into the window shows it again.
        Path file = dir.resolve("crafted.facefit.json");
        OnEdt.call(() -> { ProjectIO.write(window.document().project(), file); return null; });
        Project read = ProjectIO.read(file);
        assertArrayEquals(pulled, read.craft().orElseThrow().positions());
        OnEdt.call(() -> { window.document().replace(Project.defaultProject(), null, false); return null; });
        assertArrayEquals(standard, OnEdt.call(session::positions), "a project without a crafted face shows the standard face");
        OnEdt.call(() -> { window.document().replace(read, file, false); return null; });
        assertArrayEquals(pulled, OnEdt.call(session::positions), "the opened project's crafted face is shown");
    }

    private static double sq(double v) { return v * v; }
}
