package org.facefit.fit;

import org.facefit.correspond.HeadLandmarks;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.scanner.CylindricalScan;
import org.facefit.scanner.ScanSubject;
import org.junit.jupiter.api.Test;

import java.util.HashMap;
import java.util.Map;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.*;

class FitTest {
    static final double TOL_SCALE_REL = 0.005;
    static final double TOL_ROTATION_RAD = 1e-3;
    static final double TOL_TRANSLATION = 1e-2;
    /** Per-axis scale recovered from a 240 x 96 cylindrical scan of the head: within 2 %. */
    static final double TOL_HEAD_SCALE_REL = 0.02;
    /**
     * Scan samples are ~2.5 mm apart (1.5° at ~90 mm, 2.6 mm rows), so even a perfect fit leaves a
     * vertex about a quarter to half a spacing from its nearest sample: median within 1.5 mm.
     */
    static final double TOL_HEAD_MEDIAN_MM = 1.5;

    static double[] rotation(double ax, double ay, double az, double angle) {
        double n = Math.sqrt(ax * ax + ay * ay + az * az);
        ax /= n; ay /= n; az /= n;
        double c = Math.cos(angle), s = Math.sin(angle), t = 1 - c;
        return new double[] {
                t * ax * ax + c, t * ax * ay - s * az, t * ax * az + s * ay,
                t * ax * ay + s * az, t * ay * ay + c, t * ay * az - s * ax,
                t * ax * az - s * ay, t * ay * az + s * ax, t * az * az + c};
    }

    static double[] randomCloud(Random rnd, int n) {
        double[] p = new double[3 * n];
        for (int i = 0; i < p.length; i++) p[i] = rnd.nextGaussian() * (i % 3 == 1 ? 2 : 1);
        return p;
    }

    static double angleBetween(double[] r1, double[] r2) {
        double tr = 0;
        for (int i = 0; i < 3; i++) for (int k = 0; k < 3; k++) tr += r1[3 * k + i] * r2[3 * k + i];
        return Math.acos(Math.max(-1, Math.min(1, (tr - 1) / 2)));
    }

    @Test
    void umeyamaRecoversKnownSimilarity() {
        Random rnd = new Random(1);
        double[] src = randomCloud(rnd, 50);
        ScaledRigid truth = ScaledRigid.similarity(rotation(1, 2, 3, 0.7), 2.5, new double[] {10, -3, 4});
        double[] dst = truth.applyAll(src);
        for (int i = 0; i < dst.length; i++) dst[i] += 0.01 * rnd.nextGaussian();
        ScaledRigid est = Umeyama.estimate(src, dst);
        assertEquals(2.5, est.meanScale(), 2.5 * TOL_SCALE_REL);
        assertEquals(0, angleBetween(est.rotation(), truth.rotation()), TOL_ROTATION_RAD * 10);
        for (int a = 0; a < 3; a++) assertEquals(truth.translation()[a], est.translation()[a], TOL_TRANSLATION * 10);
    }

    @Test
    void umeyamaNeverReturnsAReflection() {
        Random rnd = new Random(2);
        double[] src = randomCloud(rnd, 30);
        double[] dst = src.clone();
        for (int i = 0; i < dst.length; i += 3) dst[i] = -dst[i]; // a mirror image
        ScaledRigid est = Umeyama.estimate(src, dst);
        double[] r = est.rotation();
        double det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) + r[2] * (r[3] * r[7] - r[4] * r[6]);
        assertEquals(1.0, det, 1e-9);
    }

    @Test
    void icpWithTenPercentOutliersConverges() {
        Random rnd = new Random(3);
        int n = 2000;
        // A bumpy surface patch, so the alignment is well determined.
        double[] src = new double[3 * n];
        for (int i = 0; i < n; i++) {
            double u = rnd.nextDouble() * 4 - 2, v = rnd.nextDouble() * 4 - 2;
            src[3 * i] = u;
            src[3 * i + 1] = v;
            src[3 * i + 2] = 0.5 * Math.sin(2 * u) * Math.cos(1.5 * v);
        }
        ScaledRigid truth = ScaledRigid.similarity(rotation(0, 1, 0.2, 0.15), 1.2, new double[] {0.3, -0.2, 0.1});
        double[] clean = truth.applyAll(src);
        int outliers = n / 10;
        double[] target = new double[clean.length + 3 * outliers];
        System.arraycopy(clean, 0, target, 0, clean.length);
        for (int i = clean.length; i < target.length; i++) target[i] = rnd.nextDouble() * 6 - 3;
        Icp.Result r = new Icp(target, Icp.Config.DEFAULT).align(src, ScaledRigid.IDENTITY);
        assertTrue(r.converged(), "ICP converged");
        assertEquals(1.2, r.transform().meanScale(), 1.2 * TOL_SCALE_REL);
        assertEquals(0, angleBetween(r.transform().rotation(), truth.rotation()), 0.01);
        assertTrue(r.residuals().median() < 1e-3, "median residual " + r.residuals().median());
    }

    @Test
    void anisotropicScaleIsRecovered() {
        Random rnd = new Random(4);
        double[] src = randomCloud(rnd, 200);
        ScaledRigid truth = new ScaledRigid(rotation(1, 0, 1, 0.4), new double[] {1.1, 0.9, 1.3}, new double[] {1, 2, 3});
        double[] dst = truth.applyAll(src);
        ScaledRigid est = new Umeyama().precompute(src, null).solveAnisotropic(dst, 50);
        for (int a = 0; a < 3; a++) assertEquals(truth.scale()[a], est.scale()[a], truth.scale()[a] * TOL_SCALE_REL);
        assertEquals(0, angleBetween(est.rotation(), truth.rotation()), TOL_ROTATION_RAD);
        // The similarity solution cannot do this well.
        ScaledRigid sim = Umeyama.estimate(src, dst);
        assertNotEquals(truth.scale()[2], sim.scale()[2], 0.05);
    }

    @Test
    void headIsScaledToASimulatedScan() {
        Mesh head = EmbeddedData.genericHead();
        double[] personScale = {1.06, 0.96, 1.03};
        ScanSubject subject = new ScanSubject(head, null, 100, personScale);
        CylindricalScan scan = subject.render(240, 96);
        double[] pts = scan.points(null);
        // Landmarks the simulator knows, slightly off as if picked by hand.
        Map<String, double[]> lm = new HashMap<>();
        Random rnd = new Random(5);
        for (Map.Entry<String, Integer> e : HeadLandmarks.embedded().all().entrySet()) {
            double[] p = subject.vertexInScanner(e.getValue());
            for (int a = 0; a < 3; a++) p[a] += rnd.nextGaussian();
            lm.put(e.getKey(), p);
        }
        HeadScanFit.Result r = HeadScanFit.fit(head, pts, lm, true, Icp.Config.DEFAULT, 100);
        for (int a = 0; a < 3; a++) {
            assertEquals(100 * personScale[a], r.transform().scale()[a], 100 * personScale[a] * TOL_HEAD_SCALE_REL, "scale axis " + a);
        }
        assertTrue(r.residuals().median() < TOL_HEAD_MEDIAN_MM, "median residual " + r.residuals().median());
        // Without landmarks, bounding boxes start it well enough too.
        HeadScanFit.Result b = HeadScanFit.fit(head, pts, null, true, Icp.Config.DEFAULT, 100);
        assertEquals("bounding boxes", b.initialisation());
        for (int a = 0; a < 3; a++) {
            assertEquals(100 * personScale[a], b.transform().scale()[a], 100 * personScale[a] * TOL_HEAD_SCALE_REL, "scale axis " + a + " (no landmarks)");
        }
    }
}
