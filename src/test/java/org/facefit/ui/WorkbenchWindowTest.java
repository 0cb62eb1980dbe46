package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.geom.AffineTransform;
import java.awt.geom.Point2D;
import java.awt.image.AffineTransformOp;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import java.util.prefs.Preferences;
import javax.imageio.ImageIO;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.template.FeatureTemplate;
import org.facefit.ui.edit.EditController;
import org.facefit.ui.edit.EditMode;
import org.facefit.ui.edit.TexturePanel;
import org.facefit.ui.edit.WorkbenchSplit;
import org.joml.Vector3d;
import org.joml.Vector3f;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/**
 * The operator's workbench in the real main window under Xvfb, driven by a Robot: the split between the
 * 3D view and the texture workspace (dragged, remembered), the whole point set moved by one drag and
 * restored by one Ctrl+Z, the Curve box's curve being the one a press drags, Ctrl+drag for depth h, and
 * undo back across two photos opened in a row. Screenshots in target/screenshots/workbench-*.png.
 */
@Tag("window")
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class WorkbenchWindowTest {
    static final long TIMEOUT_S = 90;
    /** The divider is dragged this far left (pixels); the workspace must grow by as much, within a pixel or two. */
    static final int DIVIDER_DRAG = 120, TOL_DIVIDER_PX = 3;
    /** The point set is dragged by this much (screen pixels). */
    static final int SET_DX = 36, SET_DY = 22;
    /** Texture points from screen pixels: round-off only. */
    static final double TOL_TEXELS = 1e-6;
    /** A template drag: this many pixels up in this many steps. */
    static final int DRAG_PIXELS = 24, DRAG_STEPS = 12;
    static final Path SHOTS = MainWindowFixture.SHOTS;

    static MainWindow window;
    static Robot robot;
    static String savedShare;

    @TempDir
    static Path dir;

    @BeforeAll
    static void open() throws Exception {
        System.clearProperty("facefit.depthModifier");
        savedShare = prefs().get(WorkbenchSplit.KEY, null);
        prefs().remove(WorkbenchSplit.KEY);
        robot = new Robot();
        window = MainWindowFixture.open(TIMEOUT_S);
        awaitSession();
    }

    @AfterAll
    static void close() throws Exception {
        MainWindowFixture.close(window);
        if (savedShare == null) prefs().remove(WorkbenchSplit.KEY);
        else prefs().put(WorkbenchSplit.KEY, savedShare);
    }

    static Preferences prefs() { return Preferences.userRoot().node("org/facefit/ui"); }

    @Test
    @Order(1)
    void draggingTheDividerGrowsTheTextureWorkspaceAndIsRemembered() throws Exception {
        WorkbenchSplit split = on(() -> window.editTools().split());
        assertEquals(WorkbenchSplit.DEFAULT_SHARE, on(split::textureShare), 0.02, "the texture workspace starts as large as the 3D view");
        int w0 = on(() -> window.editTools().workspace().getWidth());
        Point at = on(() -> {
            Point p = split.getLocationOnScreen();
            return new Point(p.x + split.getDividerLocation() + split.getDividerSize() / 2, p.y + split.getHeight() / 2);
        });
        drag(at.x, at.y, at.x - DIVIDER_DRAG, at.y, 0);
        settle();
        int w1 = on(() -> window.editTools().workspace().getWidth());
        assertEquals(w0 + DIVIDER_DRAG, w1, TOL_DIVIDER_PX, "the workspace grew by the drag");
        double share = on(split::textureShare);
        assertEquals(share, prefs().getDouble(WorkbenchSplit.KEY, -1), 1e-9, "the share is in the preferences for the next session");
        assertTrue(share > WorkbenchSplit.DEFAULT_SHARE, "and it is the larger share: " + share);
        assertEquals(share, WorkbenchSplit.rememberedShare(prefs()), 1e-9);
        assertTrue(on(() -> window.editTools().texturePanel().getWidth()) >= w1 - 10, "the texture panel fills the workspace");
        shot("workbench-wide.png");
    }

    @Test
    @Order(2)
    void draggingThePointSetMovesEveryPointAndOneUndoRestoresThem() throws Exception {
        EditController c = on(() -> window.editTools().controller());
        TexturePanel tp = on(() -> window.editTools().texturePanel());
        Map<Integer, TexturePoint> before = points(c);
        Point grab = on(() -> {
            window.editTools().workspace().setPointSet(true);
            tp.fit();
            Correspondence k = c.model().correspondences().all().get(0);
            Point2D p = tp.toComponent(k.texture().x(), k.texture().y());
            Point o = tp.getLocationOnScreen();
            return new Point(o.x + (int) Math.round(p.getX()), o.y + (int) Math.round(p.getY()));
        });
        double scale = on(tp::scale);
        awaitNotBusy(c);
        drag(grab.x, grab.y, grab.x + SET_DX, grab.y + SET_DY, 0);
        awaitNotBusy(c);
        shot("workbench-point-set.png");
        Map<Integer, TexturePoint> after = points(c);
        for (Map.Entry<Integer, TexturePoint> e : before.entrySet()) {
            TexturePoint a = after.get(e.getKey());
            assertEquals(e.getValue().x() + SET_DX / scale, a.x(), TOL_TEXELS, "point " + e.getKey() + " moved with the set (x)");
            assertEquals(e.getValue().y() + SET_DY / scale, a.y(), TOL_TEXELS, "point " + e.getKey() + " moved with the set (y)");
        }
        assertEquals("Move point set", on(() -> window.document().editToUndo().getPresentationName()));
        ctrlZ();
        awaitNotBusy(c);
        assertEquals(before, points(c), "one Ctrl+Z puts every point back");
        assertTrue(on(() -> window.status().messageText()).contains("Move point set"), on(() -> window.status().messageText()));
        on(() -> { window.editTools().workspace().setPointSet(false); return null; });
    }

    @Test
    @Order(4)
    void aPressDragsTheCurveChosenInTheCurveBoxWhereCurvesLieOnOneAnother() throws Exception {
        EditController c = closeUpOnMouth();
        String mouth = MappingSession.MOUTH;
        // Curves lying on one another, as the photo's fit can leave them: the lower curve set onto middle2.
        for (String k : new String[] {"w", "h"}) {
            on(() -> {
                FeatureTemplate t = c.model().template(mouth);
                c.setTemplateParameter(mouth, k + "_lower", t.parameter(k + "_middle2"));
                return null;
            });
            awaitNotBusy(c);
        }
        // A screen point on one curve where another curve is nearer.
        Object[] found = on(() -> {
            FeatureTemplate t = c.model().template(mouth);
            for (String cv : t.curveNames()) {
                double[] xyz = t.curve(cv).sampleByArcLength(EditController.CURVE_SAMPLES);
                for (int i = 3 * 8; i < xyz.length - 3 * 8; i += 3) {
                    Vector3f s = c.view().project(xyz[i], xyz[i + 1], xyz[i + 2]);
                    EditController.CurveHit nearest = c.curveAt(s.x, s.y);
                    if (nearest != null && !nearest.curve().equals(cv)) return new Object[] {cv, nearest.curve(), s};
                }
            }
            return null;
        });
        assertNotNull(found, "two mouth curves lie within the pick radius of each other");
        String chosen = (String) found[0], nearest = (String) found[1];
        Vector3f s = (Vector3f) found[2];
        on(() -> { c.selectCurve(mouth, chosen); return null; });
        FeatureTemplate t0 = on(() -> c.model().template(mouth));
        Point o = on(() -> window.view().getLocationOnScreen());
        int x = o.x + Math.round(s.x), y = o.y + Math.round(s.y);
        robot.mouseMove(x + 1, y);
        robot.mouseMove(x, y);
        robot.waitForIdle();
        EditController.CurveHit hover = on(c::hoverCurve);
        assertNotNull(hover, "the curve under the mouse is highlighted");
        assertEquals(chosen, hover.curve(), "the highlight is the curve a press drags");
        shot("workbench-curve-hover.png");
        drag(x, y, x, y - DRAG_PIXELS, 0);
        awaitNotBusy(c);
        FeatureTemplate t1 = on(() -> c.model().template(mouth));
        assertNotEquals(t0.curve(chosen).w(), t1.curve(chosen).w(), "the chosen curve " + chosen + " was dragged");
        assertEquals(t0.curve(nearest).w(), t1.curve(nearest).w(), 0, "the nearer curve " + nearest + " stayed");
        assertEquals(t0.curve(nearest).h(), t1.curve(nearest).h(), 0);
        ctrlZ();
        awaitNotBusy(c);
        assertEquals(t0.curve(chosen).w(), on(() -> c.model().template(mouth).curve(chosen).w()), 1e-12, "undo");
    }

    @Test
    @Order(5)
    void ctrlDragChangesTheDepthNotTheHeight() throws Exception {
        EditController c = closeUpOnMouth();
        String mouth = MappingSession.MOUTH, curve = org.facefit.template.MouthTemplate.UPPER1;
        on(() -> { c.selectCurve(mouth, curve); return null; });
        FeatureTemplate t0 = on(() -> c.model().template(mouth));
        Vector3f peak = on(() -> middle(c, t0.curve(curve)));
        Point o = on(() -> window.view().getLocationOnScreen());
        int x = o.x + Math.round(peak.x), y = o.y + Math.round(peak.y);
        assertEquals(curve, on(() -> c.curveForPress(x - o.x, y - o.y).curve()), "the press takes the chosen curve");
        drag(x, y, x, y - DRAG_PIXELS, KeyEvent.VK_CONTROL);
        awaitNotBusy(c);
        FeatureTemplate t1 = on(() -> c.model().template(mouth));
        assertTrue(t1.curve(curve).h() > t0.curve(curve).h(),
                "Ctrl+drag up raised h: " + t0.curve(curve).h() + " → " + t1.curve(curve).h());
        assertEquals(t0.curve(curve).w(), t1.curve(curve).w(), 0, "and left w alone");
        assertTrue(on(() -> window.isShowing()), "the window was not moved away by the gesture");
        ctrlZ();
        awaitNotBusy(c);
        on(() -> { window.editTools().setMode(EditMode.VIEW); window.view().fit(); return null; });
    }

    @Test
    @Order(3)
    void undoGoesBackAcrossTwoPhotosOpenedInARow() throws Exception {
        EditController c0 = on(() -> window.editTools().controller());
        TexturePanel tp = on(() -> window.editTools().texturePanel());
        Map<Integer, TexturePoint> start = points(c0);
        String name0 = on(window::textureName);
        int id = start.keySet().iterator().next();
        // Drag one texture point through the texture panel's state (a Robot drag of it here was seen to select the
        // point without moving it in 2 of 5 runs after the other tests; the undo below is by Robot keys).
        awaitNotBusy(c0);
        on(() -> {
            TexturePoint k = start.get(id);
            c0.textureState().pressMouse(k.x(), k.y(), 1, 0);
            c0.textureState().moveMouse(k.x() + 3, k.y() + 2, 0);
            c0.textureState().releaseMouse(k.x() + 3, k.y() + 2, 0);
            return null;
        });
        awaitNotBusy(c0);
        Map<Integer, TexturePoint> dragged = points(c0);
        assertNotEquals(start.get(id), dragged.get(id), "the drag moved point " + id);

        BufferedImage photo = on(window::photo);
        Path a = write(scaled(photo, 1.25, false), "larger.png"), b = write(scaled(photo, 0.8, true), "mirrored-smaller.png");
        on(() -> window.openTexture(a)).get(TIMEOUT_S, TimeUnit.SECONDS);
        awaitTexture("larger.png");
        assertTrue(on(() -> window.editTools().workspace().pointSetOn()), "another photo offers the Point set to align the points");
        assertTrue(on(() -> window.status().messageText()).contains("anchors"), on(() -> window.status().messageText()));
        Map<Integer, TexturePoint> onA = points(on(() -> window.editTools().controller()));
        on(() -> window.openTexture(b)).get(TIMEOUT_S, TimeUnit.SECONDS);
        awaitTexture("mirrored-smaller.png");

        ctrlZ();
        awaitSession();
        assertTrue(on(() -> window.status().textureText()).startsWith("larger.png"), on(() -> window.status().textureText()));
        assertTrue(on(() -> window.status().messageText()).contains("larger.png again"), on(() -> window.status().messageText()));
        assertEquals(onA, points(on(() -> window.editTools().controller())), "the points on larger.png are back");
        ctrlZ();
        awaitSession();
        assertTrue(on(() -> window.status().textureText()).startsWith(name0), on(() -> window.status().textureText()));
        assertTrue(on(() -> window.status().messageText()).contains(name0 + " again"), on(() -> window.status().messageText()));
        assertEquals(dragged, points(on(() -> window.editTools().controller())), "the points of the first photo are back");
        ctrlZ();
        EditController last = on(() -> window.editTools().controller());
        awaitNotBusy(last);
        assertEquals(start, points(last), "and the drag made before both photos is undone");
        String line = on(() -> window.status().messageText());
        assertTrue(line.startsWith("Undone: Move texture point " + id), line);
        shot("workbench-after-undo.png");
    }

    // ------------------------------------------------------------------ helpers

    static EditController closeUpOnMouth() throws Exception {
        EditController c = on(() -> window.editTools().controller());
        on(() -> {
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

    static Path write(BufferedImage img, String name) throws Exception {
        Path p = dir.resolve(name);
        ImageFiles.writePng(ImageFiles.fromBufferedImage(img), p);
        return p;
    }

    static Map<Integer, TexturePoint> points(EditController c) throws Exception {
        return on(() -> {
            Map<Integer, TexturePoint> m = new LinkedHashMap<>();
            for (Correspondence k : c.model().correspondences().all()) m.put(k.id(), k.texture());
            return m;
        });
    }

    /** A left drag in steps, with {@code key} (a KeyEvent.VK_ code, 0: none) held throughout. */
    static void drag(int x0, int y0, int x1, int y1, int key) {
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

    static void ctrlZ() throws Exception {
        on(() -> { window.toFront(); window.requestFocus(); return null; });
        robot.waitForIdle();
        robot.keyPress(KeyEvent.VK_CONTROL);
        robot.keyPress(KeyEvent.VK_Z);
        robot.keyRelease(KeyEvent.VK_Z);
        robot.keyRelease(KeyEvent.VK_CONTROL);
        robot.waitForIdle();
        on(() -> null);
    }

    /** Waits until the window shows the photo {@code name} and its mapping session runs. */
    static void awaitTexture(String name) throws Exception {
        waitUntil(() -> {
            try {
                return on(() -> window.status().textureText()).startsWith(name);
            } catch (Exception e) {
                throw new AssertionError(e);
            }
        }, name + " shown");
        awaitSession();
    }

    /** Waits for the mapping session of what the window shows (a rebuild after a photo or an undo). */
    static void awaitSession() throws Exception {
        waitUntil(() -> {
            try {
                return on(() -> window.editTools().starting() != null && window.editTools().starting().isDone()
                        && window.editTools().controller() != null && window.editTools().controller().isLive()
                        && !window.editTools().controller().isBusy());
            } catch (Exception e) {
                throw new AssertionError(e);
            }
        }, "the mapping session");
        on(() -> null);
    }

    static void awaitNotBusy(EditController c) throws Exception {
        waitUntil(() -> {
            try {
                return !on(c::isBusy);
            } catch (Exception e) {
                throw new AssertionError(e);
            }
        }, "the end of the gesture");
        on(() -> null);
    }

    static void waitUntil(BooleanSupplier cond, String what) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        while (!cond.getAsBoolean()) {
            if (System.nanoTime() > end) throw new AssertionError(what + " did not come within " + TIMEOUT_S + " s");
            Thread.sleep(20);
        }
    }

    static void settle() throws Exception {
        int before = on(() -> window.view().diagnostics().paintCount());
        EventQueue.invokeAndWait(() -> window.view().repaint());
        waitUntil(() -> {
            try {
                return on(() -> window.view().diagnostics().paintCount()) > before;
            } catch (Exception e) {
                throw new AssertionError(e);
            }
        }, "a frame");
        robot.waitForIdle();
    }

    static void shot(String name) throws Exception {
        settle();
        ImageIO.write(robot.createScreenCapture(on(window::getBounds)), "png", SHOTS.resolve(name).toFile());
    }

    static <T> T on(Callable<T> c) throws Exception {
        return OnEdt.call(c);
    }
}
