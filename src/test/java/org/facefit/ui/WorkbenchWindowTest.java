package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Point;
import java.awt.Robot;
import java.awt.event.KeyEvent;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import java.util.prefs.Preferences;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.mapping.MappingSession;
import org.facefit.template.FeatureTemplate;
import org.facefit.ui.edit.EditController;
import org.facefit.ui.edit.EditMode;
import org.facefit.ui.edit.TexturePanel;
import org.facefit.ui.edit.WorkbenchSplit;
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
    static WorkbenchRobot bench;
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
        bench = new WorkbenchRobot(window, robot, dir);
        bench.awaitSession();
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
        bench.drag(at.x, at.y, at.x - DIVIDER_DRAG, at.y, 0);
        bench.settle();
        int w1 = on(() -> window.editTools().workspace().getWidth());
        assertEquals(w0 + DIVIDER_DRAG, w1, TOL_DIVIDER_PX, "the workspace grew by the drag");
        double share = on(split::textureShare);
        assertEquals(share, prefs().getDouble(WorkbenchSplit.KEY, -1), 1e-9, "the share is in the preferences for the next session");
        assertTrue(share > WorkbenchSplit.DEFAULT_SHARE, "and it is the larger share: " + share);
        assertEquals(share, WorkbenchSplit.rememberedShare(prefs()), 1e-9);
        assertTrue(on(() -> window.editTools().texturePanel().getWidth()) >= w1 - 10, "the texture panel fills the workspace");
        bench.shot("workbench-wide.png");
    }

    @Test
    @Order(2)
    void draggingThePointSetMovesEveryPointAndOneUndoRestoresThem() throws Exception {
        EditController c = on(() -> window.editTools().controller());
        TexturePanel tp = on(() -> window.editTools().texturePanel());
        Map<Integer, TexturePoint> before = bench.points(c);
        Point grab = on(() -> {
            window.editTools().workspace().setPointSet(true);
            tp.fit();
            Correspondence k = c.model().correspondences().all().get(0);
            Point2D p = tp.toComponent(k.texture().x(), k.texture().y());
            Point o = tp.getLocationOnScreen();
            return new Point(o.x + (int) Math.round(p.getX()), o.y + (int) Math.round(p.getY()));
        });
        double scale = on(tp::scale);
        bench.awaitNotBusy(c);
        bench.drag(grab.x, grab.y, grab.x + SET_DX, grab.y + SET_DY, 0);
        bench.awaitNotBusy(c);
        bench.shot("workbench-point-set.png");
        Map<Integer, TexturePoint> after = bench.points(c);
        for (Map.Entry<Integer, TexturePoint> e : before.entrySet()) {
            TexturePoint a = after.get(e.getKey());
            assertEquals(e.getValue().x() + SET_DX / scale, a.x(), TOL_TEXELS, "point " + e.getKey() + " moved with the set (x)");
            assertEquals(e.getValue().y() + SET_DY / scale, a.y(), TOL_TEXELS, "point " + e.getKey() + " moved with the set (y)");
        }
        assertEquals("Move point set", on(() -> window.document().editToUndo().getPresentationName()));
        bench.ctrlZ();
        bench.awaitNotBusy(c);
        assertEquals(before, bench.points(c), "one Ctrl+Z puts every point back");
        assertTrue(on(() -> window.status().messageText()).contains("Move point set"), on(() -> window.status().messageText()));
        on(() -> { window.editTools().workspace().setPointSet(false); return null; });
    }

    @Test
    @Order(4)
    void aPressDragsTheCurveChosenInTheCurveBoxWhereCurvesLieOnOneAnother() throws Exception {
        EditController c = bench.closeUpOnMouth();
        String mouth = MappingSession.MOUTH;
        // Curves lying on one another, as the photo's fit can leave them: the lower curve set onto middle2.
        for (String k : new String[] {"w", "h"}) {
            on(() -> {
                FeatureTemplate t = c.model().template(mouth);
                c.setTemplateParameter(mouth, k + "_lower", t.parameter(k + "_middle2"));
                return null;
            });
            bench.awaitNotBusy(c);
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
        bench.shot("workbench-curve-hover.png");
        bench.drag(x, y, x, y - DRAG_PIXELS, 0);
        bench.awaitNotBusy(c);
        FeatureTemplate t1 = on(() -> c.model().template(mouth));
        assertNotEquals(t0.curve(chosen).w(), t1.curve(chosen).w(), "the chosen curve " + chosen + " was dragged");
        assertEquals(t0.curve(nearest).w(), t1.curve(nearest).w(), 0, "the nearer curve " + nearest + " stayed");
        assertEquals(t0.curve(nearest).h(), t1.curve(nearest).h(), 0);
        bench.ctrlZ();
        bench.awaitNotBusy(c);
        assertEquals(t0.curve(chosen).w(), on(() -> c.model().template(mouth).curve(chosen).w()), 1e-12, "undo");
    }

    @Test
    @Order(5)
    void ctrlDragChangesTheDepthNotTheHeight() throws Exception {
        EditController c = bench.closeUpOnMouth();
        String mouth = MappingSession.MOUTH, curve = org.facefit.template.MouthTemplate.UPPER1;
        on(() -> { c.selectCurve(mouth, curve); return null; });
        FeatureTemplate t0 = on(() -> c.model().template(mouth));
        Vector3f peak = on(() -> WorkbenchRobot.middle(c, t0.curve(curve)));
        Point o = on(() -> window.view().getLocationOnScreen());
        int x = o.x + Math.round(peak.x), y = o.y + Math.round(peak.y);
        assertEquals(curve, on(() -> c.curveForPress(x - o.x, y - o.y).curve()), "the press takes the chosen curve");
        bench.drag(x, y, x, y - DRAG_PIXELS, KeyEvent.VK_CONTROL);
        bench.awaitNotBusy(c);
        FeatureTemplate t1 = on(() -> c.model().template(mouth));
        assertTrue(t1.curve(curve).h() > t0.curve(curve).h(),
                "Ctrl+drag up raised h: " + t0.curve(curve).h() + " → " + t1.curve(curve).h());
        assertEquals(t0.curve(curve).w(), t1.curve(curve).w(), 0, "and left w alone");
        assertTrue(on(() -> window.isShowing()), "the window was not moved away by the gesture");
        bench.ctrlZ();
        bench.awaitNotBusy(c);
        on(() -> { window.editTools().setMode(EditMode.VIEW); window.view().fit(); return null; });
    }

    @Test
    @Order(3)
    void undoGoesBackAcrossTwoPhotosOpenedInARow() throws Exception {
        EditController c0 = on(() -> window.editTools().controller());
        TexturePanel tp = on(() -> window.editTools().texturePanel());
        Map<Integer, TexturePoint> start = bench.points(c0);
        String name0 = on(window::textureName);
        int id = start.keySet().iterator().next();
        // Drag one texture point through the texture panel's state (a Robot drag of it here was seen to select the
        // point without moving it in 2 of 5 runs after the other tests; the undo below is by Robot keys).
        bench.awaitNotBusy(c0);
        on(() -> {
            TexturePoint k = start.get(id);
            c0.textureState().pressMouse(k.x(), k.y(), 1, 0);
            c0.textureState().moveMouse(k.x() + 3, k.y() + 2, 0);
            c0.textureState().releaseMouse(k.x() + 3, k.y() + 2, 0);
            return null;
        });
        bench.awaitNotBusy(c0);
        Map<Integer, TexturePoint> dragged = bench.points(c0);
        assertNotEquals(start.get(id), dragged.get(id), "the drag moved point " + id);

        BufferedImage photo = on(window::photo);
        Path a = bench.write(WorkbenchRobot.scaled(photo, 1.25, false), "larger.png");
        Path b = bench.write(WorkbenchRobot.scaled(photo, 0.8, true), "mirrored-smaller.png");
        on(() -> window.openTexture(a)).get(TIMEOUT_S, TimeUnit.SECONDS);
        bench.awaitTexture("larger.png");
        assertTrue(on(() -> window.editTools().workspace().pointSetOn()), "another photo offers the Point set to align the points");
        assertTrue(on(() -> window.status().messageText()).contains("anchors"), on(() -> window.status().messageText()));
        Map<Integer, TexturePoint> onA = bench.points(on(() -> window.editTools().controller()));
        on(() -> window.openTexture(b)).get(TIMEOUT_S, TimeUnit.SECONDS);
        bench.awaitTexture("mirrored-smaller.png");

        bench.ctrlZ();
        bench.awaitSession();
        assertTrue(on(() -> window.status().textureText()).startsWith("larger.png"), on(() -> window.status().textureText()));
        assertTrue(on(() -> window.status().messageText()).contains("larger.png again"), on(() -> window.status().messageText()));
        assertEquals(onA, bench.points(on(() -> window.editTools().controller())), "the points on larger.png are back");
        bench.ctrlZ();
        bench.awaitSession();
        assertTrue(on(() -> window.status().textureText()).startsWith(name0), on(() -> window.status().textureText()));
        assertTrue(on(() -> window.status().messageText()).contains(name0 + " again"), on(() -> window.status().messageText()));
        assertEquals(dragged, bench.points(on(() -> window.editTools().controller())), "the points of the first photo are back");
        bench.ctrlZ();
        EditController last = on(() -> window.editTools().controller());
        bench.awaitNotBusy(last);
        assertEquals(start, bench.points(last), "and the drag made before both photos is undone");
        String line = on(() -> window.status().messageText());
        assertTrue(line.startsWith("Undone: Move texture point " + id), line);
        bench.shot("workbench-after-undo.png");
    }

    static <T> T on(Callable<T> c) throws Exception {
        return OnEdt.call(c);
    }
}
