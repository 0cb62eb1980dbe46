package org.facefit.ui.teach.space;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;

import javax.imageio.ImageIO;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.JSlider;

import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.FaceSpaces;
import org.facefit.project.Project;
import org.facefit.settings.Settings;
import org.facefit.teach.space.FaceSpaceStage;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.teach.TeachMenu;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The face-space lesson on screen (Xvfb), opened from the Teach menu: steps through every stage
 * with real key presses (the robot), moves the first mode slider and checks the drawn face changed,
 * does the same on a region's level (a slider per kept mode, global and regional),
 * exports a stage, and closes with Escape. Screenshots: target/screenshots/teach-space-*.png.
 */
@Tag("window")
class FaceSpaceWindowTest {
    /** Mean per-pixel change (0..765) of the canvas that counts as "the face changed". */
    static final double MIN_MEAN_CHANGE = 1.0;
    /** A stage on screen has at least this many colours (not blank). */
    static final int MIN_COLOURS = 150;
    static final long TIMEOUT_S = 120;
    /** How long the window may take to get the keyboard focus. */
    static final long FOCUS_S = 10;
    static final Path SHOTS = Path.of("target", "screenshots");

    static Robot robot;

    @BeforeAll
    static void setUp() throws Exception {
        Dialogs.use(Dialogs.headless());
        System.setProperty(Settings.CACHE_DIR, SpacePainterTest.CACHE.toAbsolutePath().toString());
        Files.createDirectories(SHOTS);
        robot = new Robot();
    }

    @AfterAll
    static void clear() {
        System.clearProperty(Settings.CACHE_DIR);
    }

    @Test
    void stepsThroughTheLessonMovesAModeAndClosesWithEscape() throws Exception {
        AtomicReference<FaceSpaceDialog> ref = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> {
            JMenu menu = new TeachMenu(null, Project::defaultProject).menu();
            JMenuItem item = null;
            for (int i = 0; i < menu.getItemCount(); i++) {
                if (menu.getItem(i) != null && menu.getItem(i).getText().startsWith("Face-space lesson")) item = menu.getItem(i);
            }
            assertNotNull(item, "Teach menu has a face-space lesson entry");
            item.doClick();
            for (Window w : Window.getWindows()) {
                if (w instanceof FaceSpaceDialog d && d.isShowing()) ref.set(d);
            }
        });
        FaceSpaceDialog dialog = ref.get();
        assertNotNull(dialog, "the menu opened the lesson");
        EventQueue.invokeAndWait(() -> {
            dialog.setSize(1500, 900);
            dialog.setLocation(20, 20);
            dialog.validate();
        });
        assertTrue(dialog.ready().await(TIMEOUT_S, TimeUnit.SECONDS), "the face space never loaded");
        for (FaceSpaceStage s : FaceSpaceStage.values()) {
            AtomicReference<FaceSpaceStage> shown = new AtomicReference<>();
            EventQueue.invokeAndWait(() -> shown.set(dialog.stage()));
            assertEquals(s, shown.get());
            BufferedImage shot = capture(dialog.getBounds(), s.fileStem() + ".png");
            assertTrue(SpacePainterTest.colours(shot) >= MIN_COLOURS, s + ": the stage looks blank");
            type(dialog, KeyEvent.VK_RIGHT);
        }
        type(dialog, KeyEvent.VK_RIGHT);
        EventQueue.invokeAndWait(() -> assertEquals(FaceSpaceStage.PROPORTION, dialog.stage(), "Right stops at the end"));
        type(dialog, KeyEvent.VK_HOME);
        EventQueue.invokeAndWait(() -> assertEquals(FaceSpaceStage.CURVES, dialog.stage()));
        type(dialog, KeyEvent.VK_END);
        EventQueue.invokeAndWait(() -> assertEquals(FaceSpaceStage.PROPORTION, dialog.stage()));
        type(dialog, KeyEvent.VK_LEFT);
        EventQueue.invokeAndWait(() -> assertEquals(FaceSpaceStage.LANDMARKS, dialog.stage()));

        // the mean and modes: +3 SD on the first mode re-shapes the face on the canvas
        EventQueue.invokeAndWait(() -> dialog.setStage(FaceSpaceStage.MODES));
        robot.waitForIdle();
        AtomicReference<BufferedImage> before = new AtomicReference<>(), after = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> {
            assertTrue(dialog.modeSliderCount() > 0, "mode sliders shown");
            assertTrue(dialog.modeSlider(0).isShowing(), "the sliders are visible in the modes stage");
            before.set(dialog.canvasImage());
        });
        EventQueue.invokeAndWait(() -> {
            JSlider s = dialog.modeSlider(0);
            s.setValue(s.getMaximum());
            after.set(dialog.canvasImage());
        });
        double change = SpacePainterTest.meanChange(before.get(), after.get());
        assertTrue(change >= MIN_MEAN_CHANGE, "+3 SD of mode 1 changed the canvas by only " + change);
        capture(dialog.getBounds(), "teach-space-3-modes-plus3sd.png");
        // the proportion stage measures the moved face
        EventQueue.invokeAndWait(() -> dialog.setStage(FaceSpaceStage.PROPORTION));
        capture(dialog.getBounds(), "teach-space-6-proportion-plus3sd.png");
        EventQueue.invokeAndWait(() -> {
            dialog.setStage(FaceSpaceStage.MODES);
            dialog.resetModes();
        });
        // the slider row reappears: wait for the layout before comparing the canvas
        robot.waitForIdle();
        EventQueue.invokeAndWait(() -> {
            assertEquals(0, SpacePainterTest.meanChange(before.get(), dialog.canvasImage()), "Mean face brings the mean back");
        });

        EventQueue.invokeAndWait(() -> dialog.modeSlider(1).setValue(dialog.modeSlider(1).getMaximum()));
        capture(dialog.getBounds(), "teach-space-3-modes-mode2.png");
        EventQueue.invokeAndWait(dialog::resetModes);

        // a region's level: a slider per kept mode of the chin's space; its +3 SD changes the face,
        // the global level keeps its own (zero) values, and Mean face clears every level
        FaceSpace space = FaceSpaces.defaultSpace();
        EventQueue.invokeAndWait(() -> {
            assertEquals(space.global().modeCount(), dialog.modeSliderCount(), "a slider per global mode");
            dialog.levelBox().setSelectedIndex(1 + FaceRegion.CHIN.ordinal());
        });
        robot.waitForIdle();
        EventQueue.invokeAndWait(() -> {
            assertEquals(space.region(FaceRegion.CHIN).modeCount(), dialog.modeSliderCount(), "a slider per chin mode");
            assertTrue(dialog.modeSlider(0).isShowing(), "the chin's sliders are visible");
            dialog.modeSlider(0).setValue(dialog.modeSlider(0).getMaximum());
            after.set(dialog.canvasImage());
        });
        double regional = SpacePainterTest.meanChange(before.get(), after.get());
        assertTrue(regional >= MIN_MEAN_CHANGE, "+3 SD of the chin's mode 1 changed the canvas by only " + regional);
        capture(dialog.getBounds(), "teach-space-3-modes-chin.png");
        EventQueue.invokeAndWait(() -> dialog.levelBox().setSelectedIndex(0));
        robot.waitForIdle();
        EventQueue.invokeAndWait(() -> {
            assertEquals(space.global().modeCount(), dialog.modeSliderCount(), "back to the global sliders");
            assertEquals(0, dialog.modeSlider(0).getValue(), "the global level kept its value");
            assertTrue(SpacePainterTest.meanChange(before.get(), dialog.canvasImage()) >= MIN_MEAN_CHANGE, "the chin change stays");
            dialog.resetModes();
        });
        robot.waitForIdle();
        EventQueue.invokeAndWait(() -> assertEquals(0, SpacePainterTest.meanChange(before.get(), dialog.canvasImage()),
                "Mean face clears the regional sliders too"));

        Path out = Files.createTempDirectory("space-export");
        AtomicReference<List<Path>> written = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> {
            try {
                written.set(dialog.exportFiles(out, false));
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        });
        assertEquals(List.of(out.resolve("teach-space-3-modes.png")), written.get());
        assertTrue(Files.isRegularFile(out.resolve("teach-space-3-modes.csv")));

        type(dialog, KeyEvent.VK_ESCAPE);
        AtomicBoolean showing = new AtomicBoolean(true);
        EventQueue.invokeAndWait(() -> showing.set(dialog.isDisplayable()));
        assertFalse(showing.get(), "Escape closes the lesson");
    }

    /** A real key press (the robot) in the focused lesson window. */
    private static void type(FaceSpaceDialog d, int key) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(FOCUS_S);
        AtomicBoolean focused = new AtomicBoolean();
        while (true) {
            EventQueue.invokeAndWait(() -> focused.set(d.isFocused() && d.getFocusOwner() != null));
            if (focused.get()) break;
            assertTrue(System.nanoTime() < end, "the lesson window never got the keyboard focus");
            // a click on the canvas focuses it, as a user's would (Xvfb has no window manager)
            AtomicReference<Point> at = new AtomicReference<>();
            EventQueue.invokeAndWait(() -> {
                Point p = d.canvas().getLocationOnScreen();
                at.set(new Point(p.x + d.canvas().getWidth() / 2, p.y + 10));
            });
            robot.mouseMove(at.get().x, at.get().y);
            robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
            robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
            robot.waitForIdle();
            Thread.sleep(50);
        }
        robot.keyPress(key);
        robot.keyRelease(key);
        robot.waitForIdle();
        // the key's action runs on the event thread: let it finish before the caller looks
        EventQueue.invokeAndWait(() -> { });
    }

    private static BufferedImage capture(Rectangle r, String name) throws Exception {
        robot.waitForIdle();
        Thread.sleep(150);
        BufferedImage img = robot.createScreenCapture(r);
        ImageIO.write(img, "png", SHOTS.resolve(name).toFile());
        return img;
    }
}
