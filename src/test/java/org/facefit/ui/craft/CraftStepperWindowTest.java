package org.facefit.ui.craft;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Robot;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import org.facefit.craft.CraftSession;
import org.facefit.facespace.ContourCurve;
import org.facefit.teach.craft.PullStage;
import org.facefit.ui.MainWindow;
import org.facefit.ui.MainWindowFixture;
import org.facefit.ui.OnEdt;
import org.facefit.ui.teach.craft.PullStepperDialog;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The pull stepper in the real window: after a pull of the nose in Craft mode, Craft → Step through a
 * pull… opens it on that pull; real keys (the robot) step through every stage (→ to the end, ← back,
 * Home, End), each stage's picture differs from the one before, Export all writes a PNG and a CSV per
 * stage, Escape closes it, and the crafted face is as it was. Pictures in target/screenshots/
 * (craft-stepper-N.png).
 */
@Tag("window")
class CraftStepperWindowTest {
    static final long TIMEOUT_S = 120, FOCUS_S = 20;
    static final Path SHOTS = MainWindowFixture.SHOTS;
    /** Pull of the nose point, mesh units (a 3 mm lift and 2 mm forward). */
    static final double[] PULL = {0, 0.03, 0.02};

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

    @Test
    void afterAPullTheStepperShowsEveryStageWithRealKeys() throws Exception {
        OnEdt.call(() -> { window.craftMode().setActive(true); return null; });
        CraftMode mode = OnEdt.call(window::craftMode);
        mode.loading().get(TIMEOUT_S, TimeUnit.SECONDS);
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        while (!OnEdt.call(mode::isReady)) assertTrue(System.nanoTime() < end, "the face space did not load");
        CraftSession session = OnEdt.call(mode::session);
        int index = session.face().curve(ContourCurve.NOSE).length / 2;
        OnEdt.call(() -> {
            assertTrue(mode.beginCurve(ContourCurve.NOSE, index));
            mode.pull(new double[] {PULL[0] / 2, PULL[1] / 2, PULL[2] / 2});
            mode.pull(PULL);
            mode.endPull();
            return null;
        });
        double[] pulled = OnEdt.call(session::positions);
        assertEquals(1, OnEdt.call(() -> session.gestures().size()));

        PullStepperDialog d = OnEdt.call(() -> {
            menuItem("craft.menu.stepper").doClick();
            for (Window w : Window.getWindows()) if (w instanceof PullStepperDialog p && p.isShowing()) return p;
            return null;
        });
        assertNotNull(d, "Craft → Step through a pull… opened no stepper");
        assertTrue(OnEdt.call(d::getTitle).contains("nose point " + index), OnEdt.call(d::getTitle));
        PullStage[] stages = PullStage.values();
        assertEquals(PullStage.SOI, OnEdt.call(d::stage));
        BufferedImage previous = shot(d, 1);
        for (int k = 1; k < stages.length; k++) {
            type(d, KeyEvent.VK_RIGHT);
            assertEquals(stages[k], OnEdt.call(d::stage), "→ goes on");
            assertTrue(OnEdt.call(d::tableRows) > 0, stages[k] + " has numbers");
            BufferedImage img = shot(d, k + 1);
            assertFalse(same(previous, img), stages[k] + " looks like the stage before");
            previous = img;
        }
        type(d, KeyEvent.VK_RIGHT);
        assertEquals(stages[stages.length - 1], OnEdt.call(d::stage), "→ stops at the last stage");
        type(d, KeyEvent.VK_LEFT);
        assertEquals(stages[stages.length - 2], OnEdt.call(d::stage), "← goes back");
        type(d, KeyEvent.VK_HOME);
        assertEquals(stages[0], OnEdt.call(d::stage), "Home: the first stage");
        type(d, KeyEvent.VK_END);
        assertEquals(stages[stages.length - 1], OnEdt.call(d::stage), "End: the last stage");

        Path out = dir.resolve("stages");
        List<Path> pngs = OnEdt.call(() -> d.exportFiles(out, true));
        assertEquals(stages.length, pngs.size());
        for (PullStage s : stages) {
            assertTrue(Files.size(out.resolve(s.fileStem() + ".png")) > 0, s.fileStem());
            assertTrue(Files.readAllLines(out.resolve(s.fileStem() + ".csv")).size() > 1, s.fileStem() + ".csv has rows");
        }
        type(d, KeyEvent.VK_ESCAPE);
        assertFalse(OnEdt.call(d::isDisplayable), "Escape closes the stepper");
        org.junit.jupiter.api.Assertions.assertArrayEquals(pulled, OnEdt.call(session::positions), "the stepper leaves the face as it is");
    }

    private static JMenuItem menuItem(String name) {
        for (int m = 0; m < window.getJMenuBar().getMenuCount(); m++) {
            JMenu menu = window.getJMenuBar().getMenu(m);
            if (menu == null) continue;
            for (int i = 0; i < menu.getItemCount(); i++) {
                JMenuItem it = menu.getItem(i);
                if (it != null && name.equals(it.getName())) return it;
            }
        }
        throw new AssertionError("no menu item " + name);
    }

    private static BufferedImage shot(PullStepperDialog d, int n) throws Exception {
        BufferedImage img = OnEdt.call(d::canvasImage);
        ImageIO.write(img, "png", SHOTS.resolve("craft-stepper-" + n + ".png").toFile());
        return img;
    }

    private static boolean same(BufferedImage a, BufferedImage b) {
        if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight()) return false;
        for (int y = 0; y < a.getHeight(); y++) for (int x = 0; x < a.getWidth(); x++) if (a.getRGB(x, y) != b.getRGB(x, y)) return false;
        return true;
    }

    /** A real key press (the robot) in the focused stepper; a click on its picture first if it has no focus yet. */
    private static void type(PullStepperDialog d, int key) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(FOCUS_S);
        while (!OnEdt.call(() -> d.isFocused() && d.getFocusOwner() != null)) {
            assertTrue(System.nanoTime() < end, "the stepper never got the keyboard focus");
            Point p = OnEdt.call(() -> {
                Point o = d.canvas().getLocationOnScreen();
                return new Point(o.x + d.canvas().getWidth() / 2, o.y + 10);
            });
            robot.mouseMove(p.x, p.y);
            robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
            robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
            robot.waitForIdle();
        }
        robot.keyPress(key);
        robot.keyRelease(key);
        robot.waitForIdle();
        EventQueue.invokeAndWait(() -> { });
    }
}
