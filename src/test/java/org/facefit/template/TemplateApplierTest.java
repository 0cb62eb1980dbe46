package org.facefit.template;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.data.EmbeddedData;
import org.facefit.deform.LaplacianDeformer;
import org.facefit.deform.RegionOfInterest;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.joml.Vector3d;
import org.junit.jupiter.api.Test;

/** Templates fitted to the embedded head's mouth and eyes, then applied (§4.4 feedback loop). */
class TemplateApplierTest {
    /** Displacement formulation: unchanged parameters reproduce the mesh up to rounding. */
    static final double TOL_UNCHANGED = 1e-12;
    /** A handle's motion is the curve's motion, evaluated exactly. */
    static final double TOL_HANDLE = 1e-12;
    /** The fixed ring and everything outside the region do not move at all. */
    static final double TOL_FIXED = 0;
    /** Bi-Laplacian overshoot allowance over the largest handle motion. */
    static final double TOL_OVERSHOOT = 0.05;
    /** Mouth and eye openings are close to parabolas: fitted RMS distance below 2 mm (0.02 dm). */
    static final double TOL_FIT_RMS = 0.02;
    /** Geodesic radius of the deformed region, decimetres (the mouth is ~0.5 dm wide). */
    static final double RADIUS = 0.3;

    static double maxDiff(double[] a, double[] b) {
        double m = 0;
        for (int i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
        return m;
    }

    @Test
    void mouthFitIsCloseAndUnchangedParametersLeaveTheHeadUnchanged() {
        Mesh head = EmbeddedData.genericHead();
        MeshTopology topo = MeshTopology.of(head);
        HeadFeatures.Feature mouth = HeadFeatures.mouth(head, topo);
        assertTrue(mouth.fit().rmsDistance() < TOL_FIT_RMS, "mouth fit rms " + mouth.fit());
        MouthTemplate t = (MouthTemplate) mouth.template();
        assertEquals(0.25, t.halfWidth(), 0.01, "L is half the 0.5 dm corner distance");
        assertTrue(t.curve(MouthTemplate.MIDDLE1).w() > 0 && t.curve(MouthTemplate.MIDDLE2).w() < 0, t.toString());
        assertTrue(t.curve(MouthTemplate.MIDDLE1).h() > 0.1, "the lips bulge forward: " + t);

        double[] before = head.positions().clone();
        long version = head.positionsVersion();
        TemplateApplier applier = TemplateApplier.precompute(head, t, mouth.contour(), RADIUS);
        applier.apply(t);
        assertTrue(maxDiff(before, head.positions()) <= TOL_UNCHANGED);
        assertEquals(version + 1, head.positionsVersion(), "apply marks the positions changed");
    }

    @Test
    void wideningTheUpperInnerLipMovesItsVerticesByTheCurveMotionOnly() {
        for (LaplacianDeformer.Energy energy : LaplacianDeformer.Energy.values()) widenUpperInnerLip(energy);
    }

    private void widenUpperInnerLip(LaplacianDeformer.Energy energy) {
        Mesh head = EmbeddedData.genericHead();
        MeshTopology topo = MeshTopology.of(head);
        HeadFeatures.Feature mouth = HeadFeatures.mouth(head, topo);
        FeatureTemplate fitted = mouth.template();
        RegionOfInterest roi = RegionOfInterest.geodesic(head, topo, TemplateApplier.contourVertices(mouth.contour()), RADIUS);
        TemplateApplier applier = TemplateApplier.precompute(head, topo, fitted, mouth.contour(), roi,
                new LaplacianDeformer(LaplacianDeformer.Weights.COTANGENT).energy(energy));
        double[] rest = head.positions().clone();

        double dw = 0.02;
        FeatureTemplate edited = fitted.copy();
        edited.setParameter("w_middle1", fitted.parameter("w_middle1") + dw);
        double[] out = applier.solve(edited);
        assertTrue(maxDiff(rest, head.positions()) == 0, "solve() leaves the mesh alone");

        Vector3d y = fitted.frame().yAxis(new Vector3d());
        double maxHandle = 0;
        for (TemplateApplier.Binding b : applier.bindings()) {
            double expect = b.curve().equals(MouthTemplate.MIDDLE1) ? dw * (1 - b.u() * b.u()) : 0;
            int v = b.vertex();
            assertEquals(expect * y.x, out[3 * v] - rest[3 * v], TOL_HANDLE);
            assertEquals(expect * y.y, out[3 * v + 1] - rest[3 * v + 1], TOL_HANDLE);
            assertEquals(expect * y.z, out[3 * v + 2] - rest[3 * v + 2], TOL_HANDLE);
            maxHandle = Math.max(maxHandle, Math.abs(expect));
        }
        assertEquals(dw, maxHandle, 0.1 * dw, "the mid-lip vertex moves by about dw");
        for (int v : roi.fixed()) for (int k = 0; k < 3; k++) assertEquals(rest[3 * v + k], out[3 * v + k], TOL_FIXED);
        int moved = 0;
        for (int v = 0; v < head.vertexCount(); v++) {
            double dx = out[3 * v] - rest[3 * v], dy = out[3 * v + 1] - rest[3 * v + 1], dz = out[3 * v + 2] - rest[3 * v + 2];
            double d = Math.sqrt(dx * dx + dy * dy + dz * dz);
            if (!roi.contains(v)) assertEquals(0, d, TOL_FIXED);
            assertTrue(d <= maxHandle * (1 + TOL_OVERSHOOT), energy + ": vertex " + v + " moved " + d + " > handles " + maxHandle);
            if (d > 0.1 * maxHandle) moved++;
        }
        assertTrue(moved > applier.bindings().size(), "the lip around the contour follows (" + moved + " vertices moved noticeably)");
    }

    @Test
    void changingLKeepsCornersOnTheCurveEnds() {
        Mesh head = EmbeddedData.genericHead();
        MeshTopology topo = MeshTopology.of(head);
        HeadFeatures.Feature mouth = HeadFeatures.mouth(head, topo);
        FeatureTemplate fitted = mouth.template();
        TemplateApplier applier = TemplateApplier.precompute(head, fitted, mouth.contour(), RADIUS);
        FeatureTemplate wider = fitted.copy();
        wider.setHalfWidth(fitted.halfWidth() * 1.1);
        applier.apply(wider);
        int left = HeadFeatures.landmark("ch_l");
        ParabolicCurve3D c = wider.curve(MouthTemplate.MIDDLE2);
        double[] end = c.point(c.t1());
        ParabolicCurve3D c0 = fitted.curve(MouthTemplate.MIDDLE2);
        double[] end0 = c0.point(c0.t1());
        // the corner keeps its (tiny) offset from the curve end and moves with it: 0.1 L along x
        for (int k = 0; k < 3; k++) assertEquals(end[k] - end0[k], head.positions()[3 * left + k] - EmbeddedData.genericHead().positions()[3 * left + k], TOL_HANDLE);
        assertEquals(0.1 * fitted.halfWidth(), Math.abs(end[0] - end0[0]) / Math.abs(fitted.frame().xAxis(new Vector3d()).x), 1e-9);
    }

    @Test
    void eyesFitAndDeform() {
        Mesh head = EmbeddedData.genericHead();
        MeshTopology topo = MeshTopology.of(head);
        for (String side : List.of("r", "l")) {
            HeadFeatures.Feature eye = HeadFeatures.eye(head, topo, side);
            assertTrue(eye.fit().rmsDistance() < TOL_FIT_RMS, side + " eye fit " + eye.fit());
            FeatureTemplate t = eye.template();
            assertTrue(t.curve(EyeTemplate.UPPER).w() > 0 && t.curve(EyeTemplate.LOWER).w() < 0, t.toString());
            TemplateApplier applier = TemplateApplier.precompute(head, t, eye.contour(), 0.15);
            double[] rest = head.positions().clone();
            assertTrue(maxDiff(rest, applier.solve(t)) <= TOL_UNCHANGED);
            FeatureTemplate open = t.copy();
            open.setParameter("w_upper", t.parameter("w_upper") + 0.01);
            double[] out = applier.solve(open);
            int ps = HeadFeatures.landmark("ps_" + side);
            assertTrue(out[3 * ps + 1] - rest[3 * ps + 1] > 0.008, "the upper lid rises at ps_" + side);
            int pi = HeadFeatures.landmark("pi_" + side);
            assertEquals(rest[3 * pi + 1], out[3 * pi + 1], TOL_HANDLE, "the lower lid handle stays");
        }
    }
}
