package org.facefit.ui.teach;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Robot;
import java.awt.event.KeyEvent;
import java.util.concurrent.Callable;
import org.facefit.ui.OnEdt;
import java.util.concurrent.TimeUnit;
import org.facefit.project.Project;
import org.facefit.teach.Stage;
import org.facefit.ui.doc.Dialogs;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The teaching stepper's keys from the moment it opens, as real key events (the Robot), without a
 * click into it first: → ↓ End Home ← step the stages, the Next button stays where it is whatever the
 * stage's title, Escape closes the window.
 */
@Tag("window")
class StepperKeysWindowTest {
    static final long TIMEOUT_S = 60;
    static final long FOCUS_S = 10;

    @Test
    void arrowsHomeEndAndEscapeWorkFromTheStart() throws Exception {
        Dialogs.use(Dialogs.headless());
        Robot robot = new Robot();
        TeachDialog d = on(() -> {
            TeachDialog t = TeachDialog.open(null, Project.defaultProject());
            t.setSize(1280, 800);
            t.setLocation(20, 20);
            return t;
        });
        try {
            assertTrue(d.ready().await(TIMEOUT_S, TimeUnit.SECONDS), "the stages were never computed");
            long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(FOCUS_S);
            while (!on(() -> d.isFocused() && d.getFocusOwner() != null)) {
                assertTrue(System.nanoTime() < end, "the stepper never got the keyboard focus when it opened");
                robot.waitForIdle();
                robot.delay(20);
            }
            Stage[] all = Stage.values();
            Point next0 = on(() -> d.nextButton().getLocationOnScreen());
            key(robot, KeyEvent.VK_RIGHT);
            assertEquals(all[1], on(d::stage), "→ goes on");
            key(robot, KeyEvent.VK_DOWN);
            assertEquals(all[2], on(d::stage), "↓ goes on");
            assertEquals(next0, on(() -> d.nextButton().getLocationOnScreen()), "Next stays where it was");
            key(robot, KeyEvent.VK_LEFT);
            assertEquals(all[1], on(d::stage), "← goes back");
            key(robot, KeyEvent.VK_END);
            assertEquals(all[all.length - 1], on(d::stage), "End: the last stage");
            assertEquals(next0, on(() -> d.nextButton().getLocationOnScreen()), "Next stays where it was");
            key(robot, KeyEvent.VK_HOME);
            assertEquals(all[0], on(d::stage), "Home: the first stage");
            key(robot, KeyEvent.VK_ESCAPE);
            assertFalse(on(d::isDisplayable), "Escape closes the stepper");
        } finally {
            EventQueue.invokeAndWait(d::dispose);
        }
    }

    private static void key(Robot robot, int code) throws Exception {
        robot.keyPress(code);
        robot.keyRelease(code);
        robot.waitForIdle();
        EventQueue.invokeAndWait(() -> { });
    }

    static <T> T on(Callable<T> c) throws Exception {
        return OnEdt.call(c);
    }
}
