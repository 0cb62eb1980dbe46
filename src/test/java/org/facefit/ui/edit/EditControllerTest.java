package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.event.InputEvent;
import java.util.List;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.template.FeatureTemplate;
import org.joml.Vector3f;
import org.junit.jupiter.api.Test;

/**
 * The editing controller on the default project's real mapping session, driven with synthetic mouse
 * positions (no window): picking, association, drags, and undo/redo of each.
 */
class EditControllerTest {
    /** The dragged curve's peak follows the mouse to this many pixels (linearised projection). */
    static final double TOL_FOLLOW_PX = 0.05;
    /** A drag must change some UV by more than this. */
    static final double MIN_UV_CHANGE = 1e-6;
    /** Undo restores parameters exactly (they are stored) up to round-off. */
    static final double TOL_PARAMS = 1e-12;
    /**
     * Undo/redo restore the UVs. A direct re-precompute is deterministic (1e-9); a template revert goes
     * through the session's iterative re-flattening (converged to 1e-10 relative, see MappingSessionTest), so 1e-8.
     */
    static final double TOL_UV_EXACT = 1e-9, TOL_UV_ITERATIVE = 1e-8;
    /** A picked point lies on the ray within this (decimetres). */
    static final double TOL_PICK = 1e-6;

    @Test
    void draggingATemplateCurveChangesWLiveAndPostsOneUndoableEdit() {
        EditFixture f = new EditFixture();
        EditController c = f.controller;
        c.setMode(EditMode.TEMPLATE);
        FeatureTemplate t0 = f.model.template(MappingSessionNames.MOUTH);
        ParabolicCurve3D curve = t0.curve("middle1");
        Vector3f peak = peakOnScreen(f, curve);
        EditController.CurveHit hit = c.curveAt(peak.x, peak.y);
        assertNotNull(hit, "a press on the curve's peak selects a curve");
        String name = hit.curve();
        curve = t0.curve(name);
        peak = peakOnScreen(f, curve);
        double[] before = t0.parameters(), uvBefore = f.model.uvs();

        double dy = -12;
        c.viewState().pressMouse(peak.x, peak.y, 1, 0);
        assertInstanceOf(DragTemplateState.class, c.viewState());
        for (int k = 1; k <= 4; k++) c.viewState().moveMouse(peak.x, peak.y + dy * k / 4, 0);
        double[] uvDuring = f.model.uvs();
        assertTrue(EditFixture.maxDifference(uvBefore, uvDuring) > MIN_UV_CHANGE, "the texture is remapped during the drag");
        c.viewState().releaseMouse(peak.x, peak.y + dy, 0);
        assertInstanceOf(PickTemplateState.class, c.viewState());
        assertEquals(1, f.undo.postedCount(), "exactly one edit per drag");

        FeatureTemplate t1 = f.model.template(MappingSessionNames.MOUTH);
        Vector3f moved = peakOnScreen(f, t1.curve(name));
        assertEquals(peak.y + dy, moved.y, TOL_FOLLOW_PX, "the peak follows the mouse");
        assertEquals(peak.x, moved.x, TOL_FOLLOW_PX);
        assertTrue(t1.curve(name).w() > curve.w(), "moving up raises w (" + curve.w() + " → " + t1.curve(name).w() + ")");
        assertEquals(curve.h(), t1.curve(name).h(), TOL_PARAMS, "a plain drag leaves h");
        assertEquals(t0.halfWidth(), t1.halfWidth(), TOL_PARAMS, "a plain drag leaves L");
        double[] after = t1.parameters(), uvAfter = f.model.uvs();

        f.undo.manager().undo();
        assertArrayEquals(before, f.model.template(MappingSessionNames.MOUTH).parameters(), TOL_PARAMS);
        assertTrue(EditFixture.maxDifference(uvBefore, f.model.uvs()) < TOL_UV_ITERATIVE, "undo restores the UVs");
        f.undo.manager().redo();
        assertArrayEquals(after, f.model.template(MappingSessionNames.MOUTH).parameters(), TOL_PARAMS);
        assertTrue(EditFixture.maxDifference(uvAfter, f.model.uvs()) < TOL_UV_ITERATIVE, "redo reapplies the UVs");
    }

    @Test
    void shiftDragChangesLAndCtrlDragChangesH() {
        System.clearProperty("facefit.depthModifier");
        EditFixture f = new EditFixture();
        EditController c = f.controller;
        c.setMode(EditMode.TEMPLATE);
        FeatureTemplate t0 = f.model.template(MappingSessionNames.MOUTH);
        Vector3f peak = peakOnScreen(f, t0.curve("middle1"));
        String name = c.curveAt(peak.x, peak.y).curve();
        c.selectCurve(MappingSessionNames.MOUTH, name);
        peak = peakOnScreen(f, t0.curve(name));
        int depth = DepthModifier.current().mask();
        assertEquals(InputEvent.CTRL_DOWN_MASK, depth, "Ctrl by default: desktops take Alt+drag");

        c.viewState().pressMouse(peak.x, peak.y, 1, depth);
        c.viewState().moveMouse(peak.x, peak.y - 5, depth);
        c.viewState().releaseMouse(peak.x, peak.y - 5, depth);
        FeatureTemplate t1 = f.model.template(MappingSessionNames.MOUTH);
        assertTrue(t1.curve(name).h() > t0.curve(name).h(), "Ctrl+up raises h");
        assertEquals(t0.curve(name).w(), t1.curve(name).w(), TOL_PARAMS, "Ctrl leaves w");

        Vector3f p1 = peakOnScreen(f, t1.curve(name));
        c.viewState().pressMouse(p1.x, p1.y, 1, InputEvent.SHIFT_DOWN_MASK);
        c.viewState().moveMouse(p1.x + 3, p1.y, InputEvent.SHIFT_DOWN_MASK);
        c.viewState().escape();
        assertEquals(t1.halfWidth(), f.model.template(MappingSessionNames.MOUTH).halfWidth(), TOL_PARAMS, "escape restores L");
        assertEquals(1, f.undo.postedCount(), "a cancelled drag posts nothing");

        Vector3f p2 = peakOnScreen(f, f.model.template(MappingSessionNames.MOUTH).curve(name));
        c.viewState().pressMouse(p2.x, p2.y, 1, InputEvent.ALT_DOWN_MASK);
        c.viewState().moveMouse(p2.x, p2.y - 5, InputEvent.ALT_DOWN_MASK);
        c.viewState().releaseMouse(p2.x, p2.y - 5, InputEvent.ALT_DOWN_MASK);
        FeatureTemplate t2 = f.model.template(MappingSessionNames.MOUTH);
        assertEquals(t1.curve(name).h(), t2.curve(name).h(), TOL_PARAMS, "Alt is not the depth key unless configured");
        try {
            System.setProperty("facefit.depthModifier", "alt");
            assertEquals(DepthModifier.ALT, DepthModifier.current(), "facefit.depthModifier chooses the key");
        } finally {
            System.clearProperty("facefit.depthModifier");
        }
    }

    @Test
    void draggingATexturePointRemapsLiveAndUndoRestoresTheUvs() {
        EditFixture f = new EditFixture();
        EditController c = f.controller;
        Correspondence target = f.model.correspondences().byId(f.model.session().controlIds()[3]);
        double[] uv0 = f.model.uvs();
        double x = target.texture().x(), y = target.texture().y();
        c.setTexturePickRadius(0.3);
        c.textureState().pressMouse(x + 0.1, y - 0.1, 1, 0);
        assertEquals(target.id(), c.selectedId());
        assertInstanceOf(DragTexturePointState.class, c.textureState());
        c.textureState().moveMouse(x + 1.1, y + 0.4, 0);
        c.textureState().moveMouse(x + 2.6, y - 1.35, 0);
        TexturePoint live = f.model.correspondences().byId(target.id()).texture();
        assertEquals(x + 2.5, live.x(), TOL_PARAMS, "the point keeps its offset from the mouse (sub-pixel)");
        assertEquals(y - 1.25, live.y(), TOL_PARAMS);
        double[] uv1 = f.model.uvs();
        assertTrue(EditFixture.maxDifference(uv0, uv1) > MIN_UV_CHANGE);
        c.textureState().releaseMouse(x + 2.6, y - 1.35, 0);
        assertEquals(1, f.undo.postedCount());
        double[] released = f.model.uvs(); // release untangles again (MappingSession.settle)

        f.undo.manager().undo();
        assertEquals(target.texture(), f.model.correspondences().byId(target.id()).texture());
        assertTrue(EditFixture.maxDifference(uv0, f.model.uvs()) < TOL_UV_EXACT);
        f.undo.manager().redo();
        assertTrue(EditFixture.maxDifference(released, f.model.uvs()) < TOL_UV_EXACT);
    }

    @Test
    void clickOnMeshThenTextureAddsANumberedCorrespondenceAndUndoRemovesIt() {
        EditFixture f = new EditFixture();
        EditController c = f.controller;
        c.setMode(EditMode.POINTS);
        int before = f.model.correspondences().size();
        int nextId = f.model.correspondences().nextId();
        // A cheek point: below-left of the view centre, away from all feature points.
        double sx = EditFixture.SIZE * 0.40, sy = EditFixture.SIZE * 0.52;
        assertEquals(-1, c.meshPointAt(sx, sy));
        c.viewState().pressMouse(sx, sy, 1, 0);
        c.viewState().releaseMouse(sx, sy, 0);
        SurfacePoint pending = c.pending();
        assertNotNull(pending, "the click placed a mesh point waiting for its texture end");
        Vector3f onScreen = f.view.project(pos(f, pending)[0], pos(f, pending)[1], pos(f, pending)[2]);
        assertEquals(sx, onScreen.x, 1e-2, "the picked point projects back under the mouse");
        assertEquals(sy, onScreen.y, 1e-2);
        assertEquals(0, f.undo.postedCount(), "a half-made correspondence is not an edit");

        // the photo clicked where the map already sends the point, a quarter pixel off on each axis
        TexturePoint mapped = EditFixture.mappedTexturePoint(f.model, pending);
        TexturePoint click = new TexturePoint(mapped.x() + 0.25, mapped.y() - 0.25);
        c.textureState().pressMouse(click.x(), click.y(), 1, 0);
        assertNull(c.pending());
        assertEquals(before + 1, f.model.correspondences().size());
        Correspondence added = f.model.correspondences().byId(nextId);
        assertEquals(click, added.texture());
        assertEquals(pending, added.mesh());
        assertEquals(nextId, c.selectedId(), "the new correspondence is selected");
        assertEquals(1, f.undo.postedCount());

        f.undo.manager().undo();
        assertEquals(before, f.model.correspondences().size());
        assertFalse(f.model.correspondences().contains(nextId));
        f.undo.manager().redo();
        assertEquals(added, f.model.correspondences().byId(nextId), "redo brings back the same id and ends");
    }

    @Test
    void pointsGoIntoTheActiveContourAfterTheSelectedOne() {
        EditFixture f = new EditFixture();
        EditController c = f.controller;
        FeatureContour border = f.model.session().project().contour(FeatureContour.Name.FACE_BORDER).orElseThrow();
        int after = border.ids().get(2), next = border.ids().get(3);
        Correspondence a = f.model.correspondences().byId(after), b = f.model.correspondences().byId(next);
        c.setMode(EditMode.POINTS);
        c.setActiveContour(FeatureContour.Name.FACE_BORDER);
        c.select(after);
        // Between two neighbours on the border, on screen and in the texture.
        Vector3f sa = f.screenOf(a), sb = f.screenOf(b);
        c.viewState().pressMouse((sa.x + sb.x) / 2, (sa.y + sb.y) / 2, 1, 0);
        c.viewState().releaseMouse((sa.x + sb.x) / 2, (sa.y + sb.y) / 2, 0);
        assertNotNull(c.pending());
        c.textureState().pressMouse((a.texture().x() + b.texture().x()) / 2, (a.texture().y() + b.texture().y()) / 2, 1, 0);
        List<Integer> ids = f.model.session().project().contour(FeatureContour.Name.FACE_BORDER).orElseThrow().ids();
        assertEquals(border.size() + 1, ids.size());
        assertEquals(c.selectedId(), ids.get(3), "inserted after the selected point");
        assertNull(f.model.problem(), "the project still maps");

        f.undo.manager().undo();
        assertEquals(border.ids(), f.model.session().project().contour(FeatureContour.Name.FACE_BORDER).orElseThrow().ids());
    }

    @Test
    void draggingAMeshPointRecomputesOnReleaseAndDeleteIsUndoable() {
        EditFixture f = new EditFixture();
        EditController c = f.controller;
        c.setMode(EditMode.POINTS);
        FeatureContour border = f.model.session().project().contour(FeatureContour.Name.FACE_BORDER).orElseThrow();
        Correspondence p = null, q = null;
        for (int k = 0; k + 1 < border.size() && p == null; k++) {
            Vector3f a = f.screenOf(f.model.correspondences().byId(border.ids().get(k)));
            Vector3f b = f.screenOf(f.model.correspondences().byId(border.ids().get(k + 1)));
            if (inView(a) && inView(b) && Math.hypot(a.x - b.x, a.y - b.y) > 40) {
                p = f.model.correspondences().byId(border.ids().get(k));
                q = f.model.correspondences().byId(border.ids().get(k + 1));
            }
        }
        assertNotNull(p, "two neighbouring face border points in view");
        Vector3f s = f.screenOf(p), sq = f.screenOf(q);
        double[] uv0 = f.model.uvs();
        c.viewState().pressMouse(s.x, s.y, 1, 0);
        assertEquals(p.id(), c.selectedId());
        assertInstanceOf(DragMeshPointState.class, c.viewState());
        // Along the border towards the next point by 40 %: far enough to reach another vertex (the
        // contour snaps its feature points to the nearest vertex, so a tiny move may change nothing).
        double ex = s.x + 0.4 * (sq.x - s.x), ey = s.y + 0.4 * (sq.y - s.y);
        c.viewState().moveMouse((s.x + ex) / 2, (s.y + ey) / 2, 0);
        c.viewState().moveMouse(ex, ey, 0);
        assertEquals(p.id(), c.previewId());
        assertEquals(p.mesh(), f.model.correspondences().byId(p.id()).mesh(), "the model changes on release only");
        c.viewState().releaseMouse(ex, ey, 0);
        SurfacePoint moved = f.model.correspondences().byId(p.id()).mesh();
        assertFalse(moved.equals(p.mesh()));
        double[] uv1 = f.model.uvs();
        assertTrue(EditFixture.maxDifference(uv0, uv1) > MIN_UV_CHANGE);
        assertEquals(1, f.undo.postedCount());

        f.undo.manager().undo();
        assertEquals(p.mesh(), f.model.correspondences().byId(p.id()).mesh());
        assertTrue(EditFixture.maxDifference(uv0, f.model.uvs()) < TOL_UV_EXACT);

        int n = f.model.correspondences().size();
        c.select(p.id());
        c.viewState().deleteSelection();
        assertEquals(n - 1, f.model.correspondences().size());
        assertEquals(-1, c.selectedId());
        f.undo.manager().undo();
        assertEquals(p, f.model.correspondences().byId(p.id()));
        assertEquals(border.ids(), f.model.session().project().contour(FeatureContour.Name.FACE_BORDER).orElseThrow().ids());
        assertTrue(EditFixture.maxDifference(uv0, f.model.uvs()) < TOL_UV_EXACT);
    }

    @Test
    void pickingFollowsTheRayAndSnapsToAVertex() {
        EditFixture f = new EditFixture(false); // picking reads the mesh only: no untangled map needed
        double sx = EditFixture.SIZE * 0.45, sy = EditFixture.SIZE * 0.47;
        SurfacePoint p = f.controller.picker().pick(f.model.mesh(), f.view, sx, sy);
        assertNotNull(p);
        assertFalse(p.isVertex());
        org.facefit.render.Ray r = f.view.ray(sx, sy);
        double[] q = pos(f, p);
        double t = (q[0] - r.origin().x()) * r.direction().x() + (q[1] - r.origin().y()) * r.direction().y() + (q[2] - r.origin().z()) * r.direction().z();
        double dx = r.origin().x() + t * r.direction().x() - q[0], dy = r.origin().y() + t * r.direction().y() - q[1], dz = r.origin().z() + t * r.direction().z() - q[2];
        assertTrue(Math.sqrt(dx * dx + dy * dy + dz * dz) < TOL_PICK, "the picked point is on the ray");
        f.controller.picker().setSnapping(true);
        SurfacePoint v = f.controller.picker().pick(f.model.mesh(), f.view, sx, sy);
        assertTrue(v.isVertex());
        assertEquals(p.nearestVertex(f.model.mesh()), v.vertex());
        assertNull(f.controller.picker().pick(f.model.mesh(), f.view, 2, 2), "the corner of the view misses the head");
    }

    @Test
    void spinnerAndMouthToggleAreUndoable() {
        EditFixture f = new EditFixture();
        EditController c = f.controller;
        String mouth = MappingSessionNames.MOUTH;
        double[] p0 = f.model.template(mouth).parameters();
        double[] uv0 = f.model.uvs();
        double w = f.model.template(mouth).parameter("w_middle1");
        c.setTemplateParameter(mouth, "w_middle1", w + 0.01);
        assertEquals(w + 0.01, f.model.template(mouth).parameter("w_middle1"), TOL_PARAMS);
        c.setOpen(mouth, false);
        assertFalse(f.model.isOpen(mouth));
        assertTrue(f.model.template(mouth).curveNames().contains("middle"), "closed: the middle curves merged");
        assertEquals(2, f.undo.postedCount());
        f.undo.manager().undo();
        assertTrue(f.model.isOpen(mouth));
        assertEquals(w + 0.01, f.model.template(mouth).parameter("w_middle1"), TOL_PARAMS, "reopening restores the middle curves");
        f.undo.manager().undo();
        assertArrayEquals(p0, f.model.template(mouth).parameters(), TOL_PARAMS);
        assertTrue(EditFixture.maxDifference(uv0, f.model.uvs()) < TOL_UV_ITERATIVE);
    }

    @Test
    void aMoveThatBreaksTheRegionIsRefusedAndReported() {
        EditFixture f = new EditFixture();
        EditController c = f.controller;
        c.setMode(EditMode.POINTS);
        FeatureContour border = f.model.session().project().contour(FeatureContour.Name.FACE_BORDER).orElseThrow();
        FeatureContour mouth = f.model.session().project().contour(FeatureContour.Name.MOUTH_INNER).orElseThrow();
        // Drag a border point into the middle of the mouth: the border would cross the mouth contour.
        Correspondence p = f.model.correspondences().byId(border.ids().get(0));
        Vector3f target = f.screenOf(f.model.correspondences().byId(mouth.ids().get(0)));
        double[] uv0 = f.model.uvs();
        c.select(p.id());
        c.viewState().pressMouse(target.x, target.y + 2, 1, InputEvent.CTRL_DOWN_MASK);
        assertNotNull(c.lastProblem(), "the refusal is reported");
        assertEquals(0, f.undo.postedCount(), "no edit for a refused move");
        assertEquals(p.mesh(), f.model.correspondences().byId(p.id()).mesh());
        assertTrue(EditFixture.maxDifference(uv0, f.model.uvs()) < TOL_UV_EXACT);
    }

    @Test
    void deletingAPointAClosedContourNeedsIsRefusedAndReported() {
        EditFixture f = new EditFixture();
        EditController c = f.controller;
        FeatureContour eye = f.model.session().project().contour(FeatureContour.Name.LEFT_EYE).orElseThrow();
        int n = f.model.correspondences().size();
        // Delete down to three points; the next deletion would leave a closed contour with two.
        for (int k = 0; k < eye.size() - 3; k++) {
            c.select(eye.ids().get(k));
            c.deleteSelection();
        }
        assertEquals(n - (eye.size() - 3), f.model.correspondences().size());
        assertEquals(eye.size() - 3, f.undo.postedCount());
        c.select(eye.ids().get(eye.size() - 1));
        c.deleteSelection();
        assertNotNull(c.lastProblem(), "the refusal is reported");
        assertEquals(n - (eye.size() - 3), f.model.correspondences().size(), "nothing deleted");
        assertEquals(eye.size() - 3, f.undo.postedCount(), "no edit for a refused delete");
    }

    private static boolean inView(Vector3f s) {
        return s.x > 50 && s.x < EditFixture.SIZE - 50 && s.y > 50 && s.y < EditFixture.SIZE - 50;
    }

    private static double[] pos(EditFixture f, SurfacePoint p) {
        return p.position(f.model.mesh(), new double[3]);
    }

    /** The curve's peak (t = 0 in its frame) on screen. */
    static Vector3f peakOnScreen(EditFixture f, ParabolicCurve3D c) {
        double[] p = new double[3];
        c.frame().toWorld(0, c.w(), c.h(), p, 0);
        return f.view.project(p[0], p[1], p[2]);
    }

    /** The session's template names. */
    static final class MappingSessionNames {
        static final String MOUTH = org.facefit.mapping.MappingSession.MOUTH;
    }
}
