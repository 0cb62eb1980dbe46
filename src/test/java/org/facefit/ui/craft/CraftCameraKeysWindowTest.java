package org.facefit.ui.craft;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.util.concurrent.TimeUnit;
import javax.swing.JComponent;
import org.facefit.render.Camera;
import org.facefit.ui.MainWindow;
import org.facefit.ui.MainWindowFixture;
import org.facefit.ui.OnEdt;
import org.facefit.ui.view.GLView;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The View menu's camera keys act on the view shown: with Craft mode showing, a real 2 (side) turns
 * Craft mode's view and leaves the workbench's; back on the workbench, 5 (right side) turns the
 * workbench's view and leaves Craft mode's.
 */
@Tag("window")
class CraftCameraKeysWindowTest {
    static final long TIMEOUT_S = 120, FOCUS_S = 20;
    static final double TOL_DEGREES = 0.5;

    static MainWindow window;
    static Robot robot;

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
    void cameraKeysTurnTheViewThatIsShowing() throws Exception {
        CraftMode mode = OnEdt.call(window::craftMode);
        GLView mapping = OnEdt.call(window::view);
        press("toolbar.craft", KeyEvent.VK_2);
        assertTrue(OnEdt.call(mode::isActive));
        GLView craft = OnEdt.call(mode::view);
        assertEquals(Camera.Preset.LEFT_SIDE.yawDegrees(), yaw(craft), TOL_DEGREES, "2 turns Craft mode's view to the side");
        assertEquals(0, yaw(mapping), TOL_DEGREES, "the workbench's view stays");
        press("toolbar.mapping", KeyEvent.VK_5);
        assertEquals(Camera.Preset.RIGHT_SIDE.yawDegrees(), yaw(mapping), TOL_DEGREES, "5 turns the workbench's view");
        assertEquals(Camera.Preset.LEFT_SIDE.yawDegrees(), yaw(craft), TOL_DEGREES, "Craft mode's view stays");
    }

    private static double yaw(GLView v) throws Exception {
        return OnEdt.call(() -> Math.toDegrees(v.camera().yaw()));
    }

    /** Clicks the tool bar button {@code name} with the robot (it focuses the window), then types {@code key}. */
    private static void press(String name, int key) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(FOCUS_S);
        do {
            assertTrue(System.nanoTime() < end, "the window never got the keyboard focus");
            Point p = OnEdt.call(() -> {
                JComponent b = (JComponent) MainWindowFixture.find(window.getRootPane(), name);
                Point o = b.getLocationOnScreen();
                return new Point(o.x + b.getWidth() / 2, o.y + b.getHeight() / 2);
            });
            robot.mouseMove(p.x, p.y);
            robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
            robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
            robot.waitForIdle();
        } while (!OnEdt.call(window::isFocused));
        EventQueue.invokeAndWait(() -> { });
        robot.keyPress(key);
        robot.keyRelease(key);
        robot.waitForIdle();
        EventQueue.invokeAndWait(() -> { });
    }
}
