package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.data.EmbeddedData;
import org.facefit.param.WeightKind;
import org.facefit.project.MappingOptions;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;
import org.junit.jupiter.api.Test;

/** The project's {@code mapping.parameterization} and {@code mapping.interpolateContours} (docs/project-format.md). */
class MappingOptionsSessionTest {
    /** Issue 3's acceptance bound on the feature error. */
    static final double MAX_FEATURE_ERROR_PX = 0.5;
    /** Chain vertices on their straight texture segment when interpolated: round-off (pixels). */
    static final double TOL_ON_SEGMENT_PX = 1e-6;
    /**
     * Without interpolation some chain vertex must leave its segment by more than this (pixels):
     * mapped by mean value coordinates w.r.t. the coarse polygon, the chain follows the flattened
     * contour's shape, which is not straight between feature points (a curved lip, eyelid, border).
     */
    static final double MIN_OFF_SEGMENT_PX = 0.5;
    /** Two parameterizations differ in the face interior by at least this much somewhere (UV units; 1e-3 ≈ 0.5 px). */
    static final double MIN_UV_DIFFERENCE = 1e-3;
    /**
     * Regression bound on the linear stage's face flips of each option on the default project, whose lips' outline
     * points are interior constraints (mean-value 317, shape-preserving 392, uniform 860 measured).
     */
    static final int MAX_FACE_FLIPS_CONVEX = 410, MAX_FACE_FLIPS_UNIFORM = 900;

    static MappingSession session(String parameterization, boolean interpolate) {
        Project p = Project.defaultProject();
        p.setMapping(new MappingOptions(parameterization, p.mapping().region(), interpolate));
        return new MappingSession(p, EmbeddedData.genericHead(), 512, 512).untangle(false); // the linear stage
    }

    @Test
    void defaultIsMeanValueInTheFormatAndTheEmbeddedProject() {
        assertEquals("mean-value", MappingOptions.defaults().parameterization());
        assertEquals("mean-value", Project.defaultProject().mapping().parameterization());
        assertEquals(WeightKind.MEAN_VALUE, new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512).weightKind());
    }

    @Test
    void theSessionHonoursTheParameterization() {
        double[][] uvs = new double[WeightKind.values().length][];
        for (WeightKind k : WeightKind.values()) {
            MappingSession s = session(k.projectName(), true);
            uvs[k.ordinal()] = s.solve();
            assertEquals(k, s.weightKind());
            MappingQuality face = s.faceQuality();
            assertTrue(face.featureErrorMaxPx() < MAX_FEATURE_ERROR_PX, k + ": " + face.summary());
            assertEquals(0, face.degenerateTriangles(), k + ": " + face.summary());
            assertTrue(face.flippedTriangles() <= (k == WeightKind.UNIFORM ? MAX_FACE_FLIPS_UNIFORM : MAX_FACE_FLIPS_CONVEX), k + ": " + face.summary());
        }
        for (int a = 0; a < uvs.length; a++) for (int b = a + 1; b < uvs.length; b++) {
            double d = 0;
            for (int i = 0; i < uvs[a].length; i++) d = Math.max(d, Math.abs(uvs[a][i] - uvs[b][i]));
            assertTrue(d > MIN_UV_DIFFERENCE, WeightKind.values()[a] + " vs " + WeightKind.values()[b] + ": " + d);
        }
    }

    /** Largest distance (px) of a contour chain vertex's UV from the straight texture segment between its feature points. */
    static double maxOffSegmentPx(MappingSession s) {
        MappingSnapshot snap = s.snapshot();
        double[] uv = snap.uv();
        double worst = 0;
        for (MappingSnapshot.Contour c : snap.contours()) {
            int[] vs = c.vertices(), f = c.featureIndex();
            for (int m = 0; m < f.length; m++) {
                int a = f[m], b = f[(m + 1) % f.length];
                double ax = uv[2 * vs[a]] * 512, ay = (1 - uv[2 * vs[a] + 1]) * 512;
                double bx = uv[2 * vs[b]] * 512, by = (1 - uv[2 * vs[b] + 1]) * 512;
                for (int k = (a + 1) % vs.length; k != b; k = (k + 1) % vs.length) {
                    double px = uv[2 * vs[k]] * 512, py = (1 - uv[2 * vs[k] + 1]) * 512;
                    worst = Math.max(worst, segmentDistance(px, py, ax, ay, bx, by));
                }
            }
        }
        return worst;
    }

    static double segmentDistance(double px, double py, double ax, double ay, double bx, double by) {
        double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
        double t = l2 == 0 ? 0 : Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l2));
        return Math.hypot(px - ax - t * dx, py - ay - t * dy);
    }

    @Test
    void withoutContourInterpolationOnlyTheFeaturePointsAreConstrained() {
        for (MappingSession.Variant variant : MappingSession.Variant.values()) {
            MappingSession on = session("mean-value", true).variant(variant);
            on.solve();
            assertTrue(on.interpolatesContours());
            assertTrue(maxOffSegmentPx(on) < TOL_ON_SEGMENT_PX, variant + ": interpolated chain off its segment by " + maxOffSegmentPx(on));
            MappingSession off = session("mean-value", false).variant(variant);
            off.solve();
            assertFalse(off.interpolatesContours());
            MappingQuality q = off.quality();
            assertTrue(q.featureErrorMaxPx() < MAX_FEATURE_ERROR_PX, variant + ": " + q.summary());
            double offSeg = maxOffSegmentPx(off);
            assertTrue(offSeg > MIN_OFF_SEGMENT_PX, variant + ": chain vertices still on the straight segments: " + offSeg);
            assertEquals(0, off.faceQuality().degenerateTriangles(), variant + ": " + off.faceQuality().summary());
        }
    }

    @Test
    void withoutInterpolationATexturePointMoveStaysARankOneUpdate() {
        int border = Project.defaultProject().contour(org.facefit.correspond.FeatureContour.Name.FACE_BORDER).orElseThrow().size();
        for (int index : new int[] {3, border + 3}) moveEqualsFullSolve(index);
    }

    /** Control {@code index} (a border or a mouth point) moved: equal to a full solve, the rest of the head included. */
    private static void moveEqualsFullSolve(int index) {
        MappingSession s = session("shape-preserving", false);
        s.solve();
        int id = s.controlIds()[index];
        var tp = s.project().correspondences().byId(id).texture();
        s.moveTexturePoint(id, tp.x() + 4, tp.y() - 3);
        double[] fast = s.uvs();
        MappingSession full = session("shape-preserving", false);
        full.project().correspondences().moveTexturePoint(id, new org.facefit.correspond.TexturePoint(tp.x() + 4, tp.y() - 3));
        double[] ref = full.solve();
        for (int i = 0; i < ref.length; i++) assertEquals(ref[i], fast[i], MappingSessionTest.TOL_REMAP, "uv " + i);
    }

    /** Drag and endDrag under the non-default options and an interior constraint end equal to a fresh session on the deformed mesh. */
    @Test
    void everyOptionEndsADragExact() {
        for (WeightKind kind : new WeightKind[] {WeightKind.SHAPE_PRESERVING, WeightKind.UNIFORM}) {
            MappingSession s = session(kind.projectName(), false);
            int nose = org.facefit.correspond.HeadLandmarks.embedded().vertex("prn");
            s.project().correspondences().add(org.facefit.correspond.SurfacePoint.ofVertex(nose), new org.facefit.correspond.TexturePoint(226, 120), "prn");
            s.solve();
            s.fitTemplates();
            double[] q = s.templateParameters(MappingSession.MOUTH);
            q[0] *= 1.05;
            s.setTemplateParameters(MappingSession.MOUTH, q);
            s.endDrag();
            double[] exact = s.uvs();
            Project p = Project.defaultProject();
            p.setMapping(s.project().mapping());
            p.correspondences().add(org.facefit.correspond.SurfacePoint.ofVertex(nose), new org.facefit.correspond.TexturePoint(226, 120), "prn");
            double[] fresh = new MappingSession(p, s.mesh().copy(), 512, 512).untangle(false).solve();
            for (int i = 0; i < exact.length; i++) assertEquals(fresh[i], exact[i], MappingSessionTest.TOL_REVERT_UV, kind + ": uv " + i);
        }
    }
}
