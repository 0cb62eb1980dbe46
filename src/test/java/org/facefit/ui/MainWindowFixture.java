package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.awt.Container;
import java.awt.EventQueue;
import java.awt.Robot;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.facefit.settings.Settings;
import org.facefit.ui.doc.Dialogs;

/**
 * The set-up the window tests share: dialogs answered headless, the light theme, the screenshot folder,
 * and the main window on the default project, handed over once its head is drawn.
 *
 * <p>Calling order, in a test class's {@code @BeforeAll}: 1. {@link #open(long)} (or
 * {@link #openMapped(long, Robot)} where the test edits the mapping), then in its {@code @AfterAll}
 * 2. {@link #close(MainWindow)}.
 */
public final class MainWindowFixture {
    /** Where the window tests write their screenshots. */
    public static final Path SHOTS = Path.of("target", "screenshots");

    private MainWindowFixture() {
    }

    /**
     * Opens the main window on the default project and waits until the view has drawn its first frame.
     *
     * @param timeoutS the longest wait for the first frame, seconds; past it the test fails
     */
    public static MainWindow open(long timeoutS) throws Exception {
        Dialogs.use(Dialogs.headless());
        System.setProperty(Settings.THEME, "light");
        Files.createDirectories(SHOTS);
        MainWindow window = FaceFitApp.open(List.of());
        assertTrue(window.view().diagnostics().firstPaint().await(timeoutS, TimeUnit.SECONDS), "the head was never drawn");
        return window;
    }

    /**
     * {@link #open(long)}, then waits (letting {@code robot} drain the event queue between looks) until the
     * mapping session has started, so the edit tools have their controller.
     */
    public static MainWindow openMapped(long timeoutS, Robot robot) throws Exception {
        MainWindow window = open(timeoutS);
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(timeoutS);
        while (OnEdt.call(() -> window.editTools().controller() == null)) {
            assertTrue(System.nanoTime() < end, "the mapping session never started");
            robot.waitForIdle();
        }
        return window;
    }

    /** Disposes the window (null: nothing was opened) and drops the theme property {@link #open} set. */
    public static void close(MainWindow window) throws Exception {
        if (window != null) dispose(window);
        System.clearProperty(Settings.THEME);
    }

    /**
     * Disposes the window and returns once its closing is done: {@code dispose()} posts windowClosed, whose
     * handler writes the recovery copy of unsaved work and waits for it, so a test's temporary recovery folder
     * may only be deleted after one more round trip through the event queue.
     */
    public static void dispose(MainWindow window) throws Exception {
        EventQueue.invokeAndWait(window::dispose);
        EventQueue.invokeAndWait(() -> { });
    }

    /** The component named {@code name} anywhere below {@code c}, depth first, or null. Call on the event thread. */
    public static Component find(Container c, String name) {
        for (Component k : c.getComponents()) {
            if (name.equals(k.getName())) return k;
            if (k instanceof Container sub) {
                Component f = find(sub, name);
                if (f != null) return f;
            }
        }
        return null;
    }
}
