package org.facefit.ui;

import java.awt.EventQueue;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.geom.AffineTransform;
import java.awt.image.AffineTransformOp;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.template.FeatureTemplate;
import org.facefit.ui.edit.EditController;
import org.facefit.ui.edit.EditMode;
import org.joml.Vector3d;
import org.joml.Vector3f;

/**
 * What {@link WorkbenchWindowTest} does to the main window with a Robot, and how it waits: drags with a key held,
 * Ctrl+Z, a close-up on the mouth, waits for a photo, a mapping session, the end of a gesture and a frame, and
 * screenshots; the photos it opens are written to {@code dir}.
 */
final class WorkbenchRobot {
    static final long TIMEOUT_S = WorkbenchWindowTest.TIMEOUT_S;
    /** A drag: this many steps. */
    static final int DRAG_STEPS = WorkbenchWindowTest.DRAG_STEPS;
    private final MainWindow window;
    private final Robot robot;
    private final Path dir;

    WorkbenchRobot(MainWindow window, Robot robot, Path dir) {
        this.window = window;
        this.robot = robot;
        this.dir = dir;
    }

    EditController closeUpOnMouth() throws Exception {
        EditController c = OnEdt.call(() -> window.editTools().controller());
        OnEdt.call(() -> {
            window.editTools().setMode(EditMode.TEMPLATE);
            FeatureTemplate t = c.model().template(MappingSession.MOUTH);
            Vector3d centre = t.frame().centre(new Vector3d());
            window.view().moveCamera(cam -> cam.target(centre.x, centre.y, centre.z).distance(12 * t.halfWidth()));
            return null;
        });
        settle();
        return c;
    }

    /** The screen position of the middle sample of a curve (by arc length). */
    static Vector3f middle(EditController c, ParabolicCurve3D cv) {
        double[] xyz = cv.sampleByArcLength(EditController.CURVE_SAMPLES);
        int i = 3 * (xyz.length / 6);
        return c.view().project(xyz[i], xyz[i + 1], xyz[i + 2]);
    }

    static BufferedImage scaled(BufferedImage img, double s, boolean mirror) {
        int w = (int) Math.round(img.getWidth() * s), h = (int) Math.round(img.getHeight() * s);
        AffineTransform t = mirror ? new AffineTransform(-s, 0, 0, s, w, 0) : AffineTransform.getScaleInstance(s, s);
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        new AffineTransformOp(t, AffineTransformOp.TYPE_BILINEAR).filter(toRgb(img), out);
        return out;
    }

    static BufferedImage toRgb(BufferedImage img) {
        BufferedImage out = new BufferedImage(img.getWidth(), img.getHeight(), BufferedImage.TYPE_INT_RGB);
        out.getGraphics().drawImage(img, 0, 0, null);
        return out;
    }

    Path write(BufferedImage img, String name) throws Exception {
        Path p = dir.resolve(name);
        ImageFiles.writePng(ImageFiles.fromBufferedImage(img), p);
        return p;
    }

    Map<Integer, TexturePoint> points(EditController c) throws Exception {
        return OnEdt.call(() -> {
            Map<Integer, TexturePoint> m = new LinkedHashMap<>();
            for (Correspondence k : c.model().correspondences().all()) m.put(k.id(), k.texture());
            return m;
        });
    }

    /** A left drag in steps, with {@code key} (a KeyEvent.VK_ code, 0: none) held throughout. */
    void drag(int x0, int y0, int x1, int y1, int key) {
        robot.mouseMove(x0, y0);
        robot.waitForIdle();
        if (key != 0) robot.keyPress(key);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int k = 1; k <= DRAG_STEPS; k++) {
            robot.mouseMove(x0 + (x1 - x0) * k / DRAG_STEPS, y0 + (y1 - y0) * k / DRAG_STEPS);
            robot.delay(20);
        }
        robot.waitForIdle();
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        if (key != 0) robot.keyRelease(key);
        robot.waitForIdle();
    }

    void ctrlZ() throws Exception {
        OnEdt.call(() -> { window.toFront(); window.requestFocus(); return null; });
        robot.waitForIdle();
        robot.keyPress(KeyEvent.VK_CONTROL);
        robot.keyPress(KeyEvent.VK_Z);
        robot.keyRelease(KeyEvent.VK_Z);
        robot.keyRelease(KeyEvent.VK_CONTROL);
        robot.waitForIdle();
        OnEdt.call(() -> null);
    }

    /** Waits until the window shows the photo {@code name} and its mapping session runs. */
    void awaitTexture(String name) throws Exception {
        waitUntil(() -> {
            try {
                return OnEdt.call(() -> window.status().textureText()).startsWith(name);
            } catch (Exception e) {
                throw new AssertionError(e);
            }
        }, name + " shown");
        awaitSession();
    }

    /** Waits for the mapping session of what the window shows (a rebuild after a photo or an undo). */
    void awaitSession() throws Exception {
        waitUntil(() -> {
            try {
                return OnEdt.call(() -> window.editTools().starting() != null && window.editTools().starting().isDone()
                        && window.editTools().controller() != null && window.editTools().controller().isLive()
                        && !window.editTools().controller().isBusy());
            } catch (Exception e) {
                throw new AssertionError(e);
            }
        }, "the mapping session");
        OnEdt.call(() -> null);
    }

    void awaitNotBusy(EditController c) throws Exception {
        waitUntil(() -> {
            try {
                return !OnEdt.call(c::isBusy);
            } catch (Exception e) {
                throw new AssertionError(e);
            }
        }, "the end of the gesture");
        OnEdt.call(() -> null);
    }

    static void waitUntil(BooleanSupplier cond, String what) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        while (!cond.getAsBoolean()) {
            if (System.nanoTime() > end) throw new AssertionError(what + " did not come within " + TIMEOUT_S + " s");
            Thread.sleep(20);
        }
    }

    void settle() throws Exception {
        int before = OnEdt.call(() -> window.view().diagnostics().paintCount());
        EventQueue.invokeAndWait(() -> window.view().repaint());
        waitUntil(() -> {
            try {
                return OnEdt.call(() -> window.view().diagnostics().paintCount()) > before;
            } catch (Exception e) {
                throw new AssertionError(e);
            }
        }, "a frame");
        robot.waitForIdle();
    }

    void shot(String name) throws Exception {
        settle();
        ImageIO.write(robot.createScreenCapture(OnEdt.call(window::getBounds)), "png", MainWindowFixture.SHOTS.resolve(name).toFile());
    }
}
