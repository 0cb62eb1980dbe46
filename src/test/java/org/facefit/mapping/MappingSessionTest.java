package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.correspond.Correspondence;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;
import org.junit.jupiter.api.Test;

class MappingSessionTest {
    /** Issue 3's acceptance bound on the feature error of the default project. */
    static final double MAX_FEATURE_ERROR_PX = 0.5;
    /** Remap by M·T against a full re-solve (same factorization, round-off only). */
    static final double TOL_REMAP = 1e-9;
    /** Drag then revert: the deformation is recomputed from the rest shape; the re-flatten is iterative to 1e-10. */
    static final double TOL_REVERT_POS = 1e-12, TOL_REVERT_UV = 1e-8;

    /**
     * Regression bound on the LINEAR stage (untangle off), not the acceptance criterion: the
     * barycentric map folds triangles at the mouth and outer eye corners (286 of 3582 face triangles
     * measured with the holes closed by {@link org.facefit.param.HoleTriangulation} for the
     * flattening, 330 with the centroid fans; see docs/mapping.md); 317 with the lips' outline
     * (MOUTH_OUTER, 18 interior point constraints whose biharmonic pull folds a few more lip
     * triangles). The untangle stage removes them ({@link #issue3NoFlippedTriangle}).
     */
    static final int MAX_FACE_FLIPS = 330;
    /**
     * Regression bound on the face's L2 stretch (Sander et al. 2001), dominated by the worst UV
     * triangles: 5.8 measured with the hole triangulation, 4392 with the centroid fans (nearly
     * collapsed corner triangles).
     */
    static final double MAX_FACE_STRETCH_L2 = 10;

    static MappingSession session() {
        return new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512);
    }

    @Test
    void linearStageStaysWithinItsRegressionBounds() {
        MappingSession s = session().untangle(false);
        s.solve();
        MappingQuality face = s.faceQuality();
        MappingQuality all = s.quality();
        System.out.println("face: " + face.summary() + "\nall: " + all.summary() + "\n" + s.timingsNanos());
        assertTrue(face.flippedTriangles() <= MAX_FACE_FLIPS, face.summary());
        assertEquals(0, face.degenerateTriangles(), face.summary());
        assertTrue(face.stretchL2() < MAX_FACE_STRETCH_L2, face.summary());
        assertTrue(all.featureErrorMaxPx() < MAX_FEATURE_ERROR_PX, all.summary());
    }

    /** Issue 3's acceptance item: the default project maps with no flipped triangle and feature error under 0.5 px. */
    @Test
    void issue3NoFlippedTriangle() {
        MappingSession s = session();
        s.solve();
        assertFoldFree(s, "without templates");
    }

    /** The same with the templates set to the parameters read off the photo (as {@code ./facefit map}). */
    @Test
    void issue3NoFlippedTriangleWithTemplates() {
        MappingSession s = session();
        s.solve();
        s.fitTemplates();
        s.textureTemplateParameters().forEach(s::setTemplateParameters);
        s.endDrag();
        assertFoldFree(s, "with templates");
    }

    /** Interior point constraints (a nose-tip control) are controls too: pinned by the untangle stage. */
    @Test
    void interiorConstraintStaysExactAndTheMapFoldFree() {
        double[] plain = InteriorConstraintsTest.px(InteriorConstraintsTest.session(InteriorConstraintsTest.base()).solve(), InteriorConstraintsTest.NOSE_TIP);
        Project p = InteriorConstraintsTest.base();
        int nose = InteriorConstraintsTest.addNoseTip(p, plain);
        MappingSession s = new MappingSession(p, EmbeddedData.genericHead(), 512, 512);
        s.solve();
        org.facefit.correspond.TexturePoint t = p.correspondences().byId(nose).texture();
        double[] at = InteriorConstraintsTest.px(s.uvs(), InteriorConstraintsTest.NOSE_TIP);
        assertEquals(t.x(), at[0], InteriorConstraintsTest.TOL_EXACT_PX);
        assertEquals(t.y(), at[1], InteriorConstraintsTest.TOL_EXACT_PX);
        assertFoldFree(s, "with a nose-tip constraint");
    }

    static void assertFoldFree(MappingSession s, String what) {
        assertTrue(s.isSettled(), what);
        MappingQuality all = s.quality(), face = s.faceQuality();
        System.out.println(what + ": face " + face.summary() + "\nall: " + all.summary() + "\n" + s.untangleResult());
        assertEquals(0, all.flippedTriangles(), what + ", whole head: " + all.summary());
        assertEquals(0, all.degenerateTriangles(), what + ", whole head: " + all.summary());
        assertEquals(0, face.flippedTriangles(), what + ", face: " + face.summary());
        assertTrue(all.featureErrorMaxPx() < MAX_FEATURE_ERROR_PX, what + ": " + all.summary());
        assertTrue(face.stretchL2() < MAX_UNTANGLED_FACE_STRETCH_L2, what + ", face: " + face.summary());
    }

    /**
     * Bound on the untangled face's L2 stretch: the untangler's energy is a barrier against slivers,
     * so the fold-free map must not buy its injectivity with near-collapsed triangles (the linear map
     * measured 5.8; the throw-away local untangling of docs/mapping.md reached 1.1·10⁷).
     */
    static final double MAX_UNTANGLED_FACE_STRETCH_L2 = 2;

    /** The linear stage: a rank-one texture-point remap equals a full re-solve (round-off only). */
    @Test
    void textureRemapEqualsFullSolve() {
        MappingSession s = session().untangle(false);
        s.solve();
        Correspondence c = s.project().correspondences().byId(s.controlIds()[5]);
        double x = c.texture().x() + 3.5, y = c.texture().y() - 2.25;
        s.moveTexturePoint(c.id(), x, y);
        double[] moved = s.uvs();
        Project p = Project.defaultProject();
        p.correspondences().moveTexturePoint(c.id(), new org.facefit.correspond.TexturePoint(x, y));
        double[] fresh = new MappingSession(p, EmbeddedData.genericHead(), 512, 512).untangle(false).solve();
        for (int i = 0; i < fresh.length; i++) assertEquals(fresh[i], moved[i], TOL_REMAP, "uv entry " + i);
    }

    /**
     * With the untangle stage on: while a texture point moves the linear map is updated by rank one
     * (equal to a fresh linear solve) and the shown map follows it; {@link MappingSession#settle()}
     * (mouse release) then gives the fresh session's fold-free map when untangles are cold.
     */
    @Test
    void textureMoveThenSettleEqualsFreshSolve() {
        MappingSession s = session().warmUntangle(false);
        s.solve();
        Correspondence c = s.project().correspondences().byId(s.controlIds()[5]);
        double x = c.texture().x() + 3.5, y = c.texture().y() - 2.25;
        s.moveTexturePoint(c.id(), x, y);
        assertTrue(!s.isSettled());
        double[] linear = s.linearUvs();
        s.settle();
        assertTrue(s.isSettled());
        double[] settled = s.uvs();
        Project p = Project.defaultProject();
        p.correspondences().moveTexturePoint(c.id(), new org.facefit.correspond.TexturePoint(x, y));
        MappingSession f = new MappingSession(p, EmbeddedData.genericHead(), 512, 512);
        double[] fresh = f.solve(), freshLinear = f.linearUvs();
        double worst = 0;
        for (int i = 0; i < fresh.length; i++) {
            assertEquals(freshLinear[i], linear[i], TOL_REMAP, "linear uv entry " + i);
            worst = Math.max(worst, Math.abs(fresh[i] - settled[i]) * 512);
        }
        assertTrue(worst < TOL_SETTLE_PX, "settled map " + worst + " px from a fresh solve");
        assertEquals(0, s.quality().flippedTriangles(), s.quality().summary());
    }

    /**
     * Warm untangle (the default) after a small texture-point move: {@link MappingSession#settle()}
     * starts from the previous fold-free map carried by the change of the linear map; it must end
     * fold-free, with every pinned vertex (controls, contours, mesh boundary) exactly on the linear
     * map, and be deterministic (a second session doing the same ends bit-for-bit equal).
     */
    @Test
    void warmSettleAfterSmallMoveIsFoldFreeWithPinsExact() {
        double[][] runs = new double[2][];
        MappingSession s = null;
        for (int run = 0; run < 2; run++) {
            s = session();
            s.solve();
            Correspondence c = s.project().correspondences().byId(s.controlIds()[5]);
            s.moveTexturePoint(c.id(), c.texture().x() + 1.5, c.texture().y() - 1.0);
            s.settle();
            assertTrue(s.isSettled());
            runs[run] = s.uvs();
        }
        assertEquals(0, s.quality().flippedTriangles(), s.quality().summary());
        assertEquals(0, s.untangleResult().badAfter(), s.untangleResult().toString());
        double[] linear = s.linearUvs(), shown = runs[0];
        MappingSnapshot snap = s.snapshot();
        java.util.List<Integer> pinned = new java.util.ArrayList<>();
        for (int v : snap.featureVertices()) pinned.add(v);
        for (MappingSnapshot.Contour k : snap.contours()) for (int v : k.vertices()) pinned.add(v);
        for (int[] loop : org.facefit.mesh.MeshTopology.of(s.mesh()).boundaryLoops()) for (int v : loop) pinned.add(v);
        for (int v : pinned) {
            assertEquals(linear[2 * v], shown[2 * v], TOL_PIN_UV, "pinned vertex " + v + " u");
            assertEquals(linear[2 * v + 1], shown[2 * v + 1], TOL_PIN_UV, "pinned vertex " + v + " v");
        }
        for (int i = 0; i < shown.length; i++) assertEquals(runs[0][i], runs[1][i], 0.0, "warm untangle not deterministic at " + i);
    }

    /** Pinned vertices are never moved: the warm start adds U_prev − L_prev, exactly 0 there. */
    static final double TOL_PIN_UV = 0.0;

    /**
     * Settled map against a fresh solve, in pixels: settle() recomputes the linear map in full (the
     * same arithmetic as the fresh solve) and the untangler is deterministic, so only round-off
     * remains. (Untangling the rank-one-updated linear map instead, whose entries differ by 1e-15,
     * ended 0.21 px away: the L-BFGS iterations amplify round-off.)
     */
    static final double TOL_SETTLE_PX = 1e-6;

    @Test
    void dragWithUnchangedParametersChangesNothing() {
        MappingSession s = session().untangle(false);
        s.solve();
        s.fitTemplates();
        Mesh m = s.mesh();
        double[] pos = m.positions().clone(), uv = s.uvs();
        long pv = m.positionsVersion();
        for (String t : s.templateNames()) s.setTemplateParameters(t, s.templateParameters(t));
        s.endDrag();
        assertEquals(pv, m.positionsVersion());
        for (int i = 0; i < pos.length; i++) assertEquals(pos[i], m.positions()[i], 0.0);
        double[] after = s.uvs();
        for (int i = 0; i < uv.length; i++) assertEquals(uv[i], after[i], 0.0);
    }

    @Test
    void dragThenRevertReturnsToTheOriginal() {
        MappingSession s = session().untangle(false);
        s.solve();
        s.fitTemplates();
        Mesh m = s.mesh();
        double[] pos = m.positions().clone(), uv = s.uvs();
        TemplateState before = s.templateState();
        double[] p = s.templateParameters(MappingSession.MOUTH);
        for (int step = 1; step <= 5; step++) {
            double[] q = p.clone();
            q[0] *= 1 + 0.02 * step;
            for (int i = 1; i < q.length; i++) q[i] += 0.004 * step;
            s.setTemplateParameters(MappingSession.MOUTH, q);
        }
        s.endDrag();
        assertTrue(m.positionsVersion() > 0);
        MappingQuality dragged = s.quality();
        System.out.println("dragged: " + dragged.summary() + "\n" + s.timingsNanos());
        s.restoreTemplateState(before);
        for (int i = 0; i < pos.length; i++) assertEquals(pos[i], m.positions()[i], TOL_REVERT_POS, "position " + i);
        double[] back = s.uvs();
        for (int i = 0; i < uv.length; i++) assertEquals(uv[i], back[i], TOL_REVERT_UV, "uv " + i);
    }

    /** A drag step recomputes only the rows of M whose flat position moved (TemplateDrag.FLAT_TOLERANCE); its UVs
     *  stay within half a texture pixel of the exact map that endDrag rebuilds. */
    static final double TOL_DRAG_APPROX_PX = 0.5;

    @Test
    void dragStepIsCloseToTheExactMapAndEndDragMakesItExact() {
        MappingSession s = session().untangle(false);
        s.solve();
        s.fitTemplates();
        double[] q = s.templateParameters(MappingSession.MOUTH);
        q[0] *= 1.05;
        s.setTemplateParameters(MappingSession.MOUTH, q);
        assertTrue(s.lastDragRowCount() < s.mesh().vertexCount());
        assertTrue(s.lastDragWindowUnknowns() > 0 && s.lastDragWindowUnknowns() < s.flatteningUnknowns(),
                "the mouth drag re-flattens a window: " + s.lastDragWindowUnknowns() + " of " + s.flatteningUnknowns());
        double[] approx = s.uvs();
        s.endDrag();
        double[] exact = s.uvs();
        Project p = Project.defaultProject();
        double[] fresh = new MappingSession(p, s.mesh().copy(), 512, 512).untangle(false).solve();
        double worst = 0;
        for (int i = 0; i < exact.length; i++) {
            worst = Math.max(worst, Math.abs(approx[i] - exact[i]) * 512);
            assertEquals(fresh[i], exact[i], TOL_REVERT_UV, "uv " + i + " after endDrag vs a fresh session on the deformed mesh");
        }
        System.out.println("windowed drag step: max " + worst + " px from the exact map");
        assertTrue(worst < TOL_DRAG_APPROX_PX, "drag-step UVs off by " + worst + " px");
    }

    /** Switching templates within one drag (window of the mouth, then the eye) still ends exact. */
    @Test
    void dragOfTwoTemplatesInOneDragEndsExact() {
        MappingSession s = session().untangle(false);
        s.solve();
        s.fitTemplates();
        double[] q = s.templateParameters(MappingSession.MOUTH);
        q[0] *= 1.04;
        s.setTemplateParameters(MappingSession.MOUTH, q);
        double[] e = s.templateParameters(MappingSession.LEFT_EYE);
        e[0] *= 1.05;
        s.setTemplateParameters(MappingSession.LEFT_EYE, e);
        e[0] *= 1.02;
        s.setTemplateParameters(MappingSession.LEFT_EYE, e);
        q[0] *= 1.02;
        s.setTemplateParameters(MappingSession.MOUTH, q);
        double[] approx = s.uvs();
        s.endDrag();
        double[] exact = s.uvs();
        double[] fresh = new MappingSession(Project.defaultProject(), s.mesh().copy(), 512, 512).untangle(false).solve();
        double worst = 0;
        for (int i = 0; i < exact.length; i++) {
            worst = Math.max(worst, Math.abs(approx[i] - exact[i]) * 512);
            assertEquals(fresh[i], exact[i], TOL_REVERT_UV, "uv " + i + " after endDrag vs a fresh session on the deformed mesh");
        }
        assertTrue(worst < TOL_DRAG_APPROX_PX, "drag-step UVs off by " + worst + " px");
    }
}
