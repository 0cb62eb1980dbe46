package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.facefit.correspond.HeadLandmarks;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;
import org.junit.jupiter.api.Test;

/** Interior point constraints (issue 3): correspondences inside the face on no contour drive the map. */
class InteriorConstraintsTest {
    static final int SIZE = 512;
    /** Issue 3's acceptance bound on the feature error. */
    static final double MAX_FEATURE_ERROR_PX = 0.5;
    /** The constraint is met exactly by construction (S·K = I): round-off, pixels. */
    static final double TOL_EXACT_PX = 1e-6;
    /** Rank-one updates against a full solve (round-off only), UV units. */
    static final double TOL_REMAP = 1e-9;
    /** How far the nose-tip texture point is moved off the plain mapping (the brief's 5 px). */
    static final double OFFSET_PX = 5;
    /**
     * New face flips a 5 px nose-tip pull may introduce: none — the correction is a smooth
     * (biharmonic) bump over the whole face, its gradient is about offset / face radius ≈ 5/100,
     * far too small to turn a triangle over.
     */
    static final int MAX_NEW_FLIPS = 0;
    /**
     * The bump peaks at the constraint: no vertex moves more than this multiple of the offset. A
     * biharmonic function obeys no maximum principle, so the peak may sit a little off the
     * constraint vertex; 1.25 is a loose bound on that.
     */
    static final double MAX_MOVE_FACTOR = 1.25;
    /**
     * Smooth at the constraint (C¹, no spike): each neighbour of the nose tip moves by at least this
     * fraction of the tip's own displacement (a harmonic field, log-singular at a point, moved the
     * one-ring by far less and folded it at 10 px).
     */
    static final double MIN_RING_FOLLOW = 0.8;

    static final int NOSE_TIP = HeadLandmarks.embedded().vertex("prn");

    static double[] px(double[] uv, int v) { return new double[] {uv[2 * v] * SIZE, (1 - uv[2 * v + 1]) * SIZE}; }

    /** The linear stage (untangle off): these tests are about the linear map M·T with interior constraints. */
    /**
     * The default project without the lips' outline (MOUTH_OUTER), whose feature points are interior
     * constraints of their own: these tests place every interior constraint themselves.
     */
    static Project base() {
        Project p = Project.defaultProject();
        FeatureContour outline = p.contour(FeatureContour.Name.MOUTH_OUTER).orElseThrow();
        p.removeContour(FeatureContour.Name.MOUTH_OUTER);
        for (int id : outline.ids()) p.correspondences().remove(id);
        return p;
    }

    static MappingSession session(Project p) { return new MappingSession(p, EmbeddedData.genericHead(), SIZE, SIZE).untangle(false); }

    /** The default project plus a nose-tip correspondence OFFSET_PX off where the plain mapping puts it; returns its id. */
    static int addNoseTip(Project p, double[] plainPx) {
        double[] t = {plainPx[0] + 0.6 * OFFSET_PX, plainPx[1] - 0.8 * OFFSET_PX};
        return p.correspondences().add(SurfacePoint.ofVertex(NOSE_TIP), new TexturePoint(t[0], t[1]), "prn").id();
    }

    @Test
    void aNoseTipCorrespondenceLandsOnItsTexturePointAndTheRestFollowsSmoothly() {
        MappingSession plain = session(base());
        double[] uv0 = plain.solve();
        int flips0 = plain.faceQuality().flippedTriangles();
        double[] before = px(uv0, NOSE_TIP);

        Project p = base();
        int id = addNoseTip(p, before);
        MappingSession s = session(p);
        double[] uv = s.solve();
        assertEquals(List.of(id), s.interiorConstraintIds());
        assertTrue(s.ignoredCorrespondences().isEmpty(), "ignored " + s.ignoredCorrespondences());
        int[] ids = s.controlIds();
        assertEquals(id, ids[ids.length - 1], "the constraint is a control of the session");
        assertEquals(NOSE_TIP, s.snapshot().featureVertices()[ids.length - 1]);

        TexturePoint target = p.correspondences().byId(id).texture();
        double[] after = px(uv, NOSE_TIP);
        assertEquals(target.x(), after[0], TOL_EXACT_PX);
        assertEquals(target.y(), after[1], TOL_EXACT_PX);
        MappingQuality face = s.faceQuality();
        assertTrue(face.featureErrorMaxPx() < MAX_FEATURE_ERROR_PX, face.summary());
        System.out.println("interior constraint: face flips " + flips0 + " -> " + face.flippedTriangles());
        assertTrue(face.flippedTriangles() <= flips0 + MAX_NEW_FLIPS, "flips " + flips0 + " → " + face.flippedTriangles());

        // smooth: nothing moves more than the offset, the contours do not move, the neighbours follow
        Mesh m = s.mesh();
        double maxMove = 0;
        for (int v = 0; v < m.vertexCount(); v++) maxMove = Math.max(maxMove, Math.hypot(uv[2 * v] - uv0[2 * v], uv[2 * v + 1] - uv0[2 * v + 1]) * SIZE);
        System.out.println("interior constraint: max move " + maxMove + " px");
        assertTrue(maxMove <= MAX_MOVE_FACTOR * OFFSET_PX, "max move " + maxMove);
        for (MappingSnapshot.Contour c : s.snapshot().contours()) {
            for (int v : c.vertices()) {
                assertEquals(uv0[2 * v], uv[2 * v], TOL_REMAP, c.name() + " vertex " + v);
                assertEquals(uv0[2 * v + 1], uv[2 * v + 1], TOL_REMAP, c.name() + " vertex " + v);
            }
        }
        org.facefit.mesh.MeshTopology topo = org.facefit.mesh.MeshTopology.of(m);
        for (int j = 0; j < topo.degree(NOSE_TIP); j++) {
            int n = topo.neighbor(NOSE_TIP, j);
            double move = Math.hypot(uv[2 * n] - uv0[2 * n], uv[2 * n + 1] - uv0[2 * n + 1]) * SIZE;
            assertTrue(move >= MIN_RING_FOLLOW * OFFSET_PX && move <= MAX_MOVE_FACTOR * OFFSET_PX, "neighbour " + n + " moved " + move);
        }
    }

    @Test
    void noseTipAndChinTogetherBothLandWithoutNewFlips() {
        MappingSession plain = session(base());
        double[] uv0 = plain.solve();
        int flips0 = plain.faceQuality().flippedTriangles();
        int chin = HeadLandmarks.embedded().vertex("pg");
        Project p = base();
        int nose = addNoseTip(p, px(uv0, NOSE_TIP));
        double[] c0 = px(uv0, chin);
        int chinId = p.correspondences().add(SurfacePoint.ofVertex(chin), new TexturePoint(c0[0] - 0.8 * OFFSET_PX, c0[1] + 0.6 * OFFSET_PX), "pg").id();
        MappingSession s = session(p);
        double[] uv = s.solve();
        assertEquals(List.of(nose, chinId), s.interiorConstraintIds());
        for (int id : new int[] {nose, chinId}) {
            TexturePoint t = p.correspondences().byId(id).texture();
            double[] at = px(uv, p.correspondences().byId(id).mesh().vertex());
            assertEquals(t.x(), at[0], TOL_EXACT_PX, "correspondence " + id);
            assertEquals(t.y(), at[1], TOL_EXACT_PX, "correspondence " + id);
        }
        MappingQuality face = s.faceQuality();
        assertTrue(face.featureErrorMaxPx() < MAX_FEATURE_ERROR_PX, face.summary());
        assertTrue(face.flippedTriangles() <= flips0 + MAX_NEW_FLIPS, "flips " + flips0 + " → " + face.flippedTriangles());
    }

    @Test
    void movingTexturePointsStaysRankOneAndEqualsAFullSolve() {
        double[] before = px(session(base()).solve(), NOSE_TIP);
        for (MappingSession.Variant variant : MappingSession.Variant.values()) {
            Project p = base();
            int nose = addNoseTip(p, before);
            MappingSession s = session(p).variant(variant);
            s.solve();
            int contourId = s.controlIds()[5];
            TexturePoint tc = p.correspondences().byId(contourId).texture();
            s.moveTexturePoint(contourId, tc.x() + 3, tc.y() + 2);
            TexturePoint tn = p.correspondences().byId(nose).texture();
            s.moveTexturePoint(nose, tn.x() - 2, tn.y() + 1);
            double[] fast = s.uvs();
            Project q = base();
            addNoseTip(q, before);
            q.correspondences().moveTexturePoint(contourId, new TexturePoint(tc.x() + 3, tc.y() + 2));
            q.correspondences().moveTexturePoint(nose, new TexturePoint(tn.x() - 2, tn.y() + 1));
            double[] full = session(q).variant(variant).solve();
            for (int i = 0; i < full.length; i++) assertEquals(full[i], fast[i], TOL_REMAP, variant + " uv " + i);
            double[] at = px(fast, NOSE_TIP);
            assertEquals(tn.x() - 2, at[0], TOL_EXACT_PX, variant.name());
            assertEquals(tn.y() + 1, at[1], TOL_EXACT_PX, variant.name());
        }
    }

    @Test
    void aPointOnATriangleLandsExactlyAndPointsOutsideTheFaceAreIgnored() {
        Mesh head = EmbeddedData.genericHead();
        MappingSession plain = session(base());
        double[] uv0 = plain.solve();
        // a triangle of the nose tip, at barycentric (0.2, 0.3, 0.5)
        int tri = -1;
        for (int t = 0; t < head.triangleCount() && tri < 0; t++) for (int c = 0; c < 3; c++) if (head.vertex(t, c) == NOSE_TIP) tri = t;
        double[] b = {0.2, 0.3, 0.5};
        double x = 0, y = 0;
        for (int c = 0; c < 3; c++) { double[] q = px(uv0, head.vertex(tri, c)); x += b[c] * q[0]; y += b[c] * q[1]; }
        Project p = base();
        int id = p.correspondences().add(SurfacePoint.onTriangle(tri, b[0], b[1], b[2]), new TexturePoint(x + 3, y - 4), null).id();
        // the rightmost vertex of the head (an ear): outside the face region
        int ear = 0;
        for (int v = 1; v < head.vertexCount(); v++) if (head.x(v) > head.x(ear)) ear = v;
        int out = p.correspondences().add(SurfacePoint.ofVertex(ear), new TexturePoint(500, 250), "ear").id();
        MappingSession s = session(p);
        double[] uv = s.solve();
        assertEquals(List.of(id), s.interiorConstraintIds());
        assertEquals(List.of(out), s.ignoredCorrespondences());
        int[] pinned = s.interiorConstraintVertices();
        assertEquals(3, pinned.length, "the nose-tip triangle's corners (none on a contour)");
        for (int c = 0; c < 3; c++) assertTrue(java.util.Arrays.binarySearch(pinned, head.vertex(tri, c)) >= 0);
        double ux = 0, uy = 0;
        for (int c = 0; c < 3; c++) { double[] q = px(uv, head.vertex(tri, c)); ux += b[c] * q[0]; uy += b[c] * q[1]; }
        assertEquals(x + 3, ux, TOL_EXACT_PX);
        assertEquals(y - 4, uy, TOL_EXACT_PX);
    }

    @Test
    void addingAndRemovingAnInteriorCorrespondenceThroughTheSession() {
        MappingSession s = session(base());
        double[] before = px(s.solve(), NOSE_TIP);
        int controls = s.controlIds().length;
        int id = s.addInteriorCorrespondence(SurfacePoint.ofVertex(NOSE_TIP), new TexturePoint(before[0] + 2, before[1] + 2), "prn");
        assertEquals(List.of(id), s.interiorConstraintIds());
        assertEquals(controls + 1, s.controlIds().length);
        double[] at = px(s.uvs(), NOSE_TIP);
        assertEquals(before[0] + 2, at[0], TOL_EXACT_PX);
        assertEquals(before[1] + 2, at[1], TOL_EXACT_PX);
        s.removeCorrespondence(id);
        assertTrue(s.interiorConstraintIds().isEmpty());
        at = px(s.uvs(), NOSE_TIP);
        assertEquals(before[0], at[0], TOL_EXACT_PX);
        assertEquals(before[1], at[1], TOL_EXACT_PX);
    }

    @Test
    void theConstraintHoldsThroughATemplateDrag() {
        double[] before = px(session(base()).solve(), NOSE_TIP);
        Project p = base();
        int id = addNoseTip(p, before);
        MappingSession s = session(p);
        s.solve();
        s.fitTemplates();
        double[] par = s.templateParameters(MappingSession.MOUTH);
        par[0] *= 1.05;
        s.setTemplateParameters(MappingSession.MOUTH, par);
        assertTrue(s.lastDragWindowUnknowns() > 0, "the windowed drag path (rows remapped, correction re-applied)");
        TexturePoint t = p.correspondences().byId(id).texture();
        double[] at = px(s.uvs(), NOSE_TIP);
        assertEquals(t.x(), at[0], TOL_EXACT_PX, "during the drag");
        assertEquals(t.y(), at[1], TOL_EXACT_PX, "during the drag");
        s.endDrag();
        at = px(s.uvs(), NOSE_TIP);
        assertEquals(t.x(), at[0], TOL_EXACT_PX, "after the drag");
        assertEquals(t.y(), at[1], TOL_EXACT_PX, "after the drag");
    }
}
