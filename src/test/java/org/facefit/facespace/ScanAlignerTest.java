package org.facefit.facespace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;
import org.facefit.fit.ScaledRigid;
import org.facefit.fit.Umeyama;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class ScanAlignerTest {
    /** Landmarks land on the scan's landmarks (the bound). */
    private static final double LANDMARKS = 1e-6;
    /** A similarity of the reference, re-triangulated, comes back to round-off. */
    private static final double EXACT = 1e-7;
    /**
     * With a smooth non-rigid bump of 2 mm amplitude: RMS vertex error over the face regions, in dm
     * (0.5 mm; measured 0.43 mm, and 1.6 mm over the whole head, whose back is far from every landmark).
     */
    private static final double BUMP_RMS = 0.005;

    private static ReferenceModel ref;

    @BeforeAll
    static void load() {
        ref = ReferenceModel.embedded();
    }

    /** The reference under p → s·R·bump(p) + t, midpoint-subdivided (other topology), with its landmarks. */
    static Mesh scan(double s, double bump, Map<String, double[]> landmarksOut) {
        double a = Math.toRadians(12), c = Math.cos(a), sn = Math.sin(a);
        double[] t = {0.3, -0.2, 0.1};
        Mesh m = ref.mesh().copy();
        double[] p = m.positions();
        for (int v = 0; v < m.vertexCount(); v++) {
            double x = p[3 * v], y = p[3 * v + 1], z = p[3 * v + 2];
            x += bump * Math.sin(3 * y);
            z += bump * Math.cos(4 * x);
            p[3 * v] = s * (c * x + sn * z) + t[0];
            p[3 * v + 1] = s * y + t[1];
            p[3 * v + 2] = s * (-sn * x + c * z) + t[2];
        }
        for (Map.Entry<String, Integer> e : ref.landmarks().entrySet()) {
            int v = e.getValue();
            landmarksOut.put(e.getKey(), new double[] {p[3 * v], p[3 * v + 1], p[3 * v + 2]});
        }
        Mesh sub = Subdivision.midpoint(Mesh.of(p, m.triangles()), 1);
        assertTrue(sub.vertexCount() > 3 * m.vertexCount(), "re-triangulated");
        return sub;
    }

    @Test
    void similarityOfTheReferenceComesBack() {
        Map<String, double[]> lm = new LinkedHashMap<>();
        Mesh scan = scan(1.0, 0, lm);
        ScanAligner.Result r = new ScanAligner(ref, ScanAligner.DEFAULT_LAMBDA).align(scan, lm);
        double[] p = ref.mesh().positions();
        double max = 0;
        for (int i = 0; i < p.length; i++) max = Math.max(max, Math.abs(p[i] - r.positions()[i]));
        assertTrue(max < EXACT, "max coordinate error " + max);
        assertTrue(r.maxResidual() < EXACT, "residual " + r.maxResidual());
        assertEquals(1.0, r.scale(), 1e-9);
    }

    @Test
    void scanSizeIsKept() {
        Map<String, double[]> lm = new LinkedHashMap<>();
        Mesh scan = scan(1.2, 0, lm);
        ScanAligner.Result r = new ScanAligner(ref, ScanAligner.DEFAULT_LAMBDA).align(scan, lm);
        double[] p = ref.mesh().positions(), c = new double[3];
        // the aligner scales about the centroid of its landmarks, one per reference vertex
        Set<Integer> distinct = new LinkedHashSet<>(ref.landmarks().values());
        for (int v : distinct) for (int k = 0; k < 3; k++) c[k] += p[3 * v + k] / distinct.size();
        double max = 0;
        for (int v = 0; v < p.length / 3; v++) {
            for (int k = 0; k < 3; k++) max = Math.max(max, Math.abs(c[k] + 1.2 * (p[3 * v + k] - c[k]) - r.positions()[3 * v + k]));
        }
        assertTrue(max < EXACT, "max coordinate error " + max);
    }

    @Test
    void bumpedScanComesBackWithinTolerance() {
        Map<String, double[]> lm = new LinkedHashMap<>();
        double bump = 0.02;
        Mesh scan = scan(1.0, bump, lm);
        ScanAligner.Result r = new ScanAligner(ref, ScanAligner.DEFAULT_LAMBDA).align(scan, lm);
        // the known answer: the bumped reference, in the frame the aligner chose (fit by its landmarks)
        double[] p = ref.mesh().positions(), expected = new double[p.length];
        for (int v = 0; v < p.length / 3; v++) {
            expected[3 * v] = p[3 * v] + bump * Math.sin(3 * p[3 * v + 1]);
            expected[3 * v + 1] = p[3 * v + 1];
            expected[3 * v + 2] = p[3 * v + 2] + bump * Math.cos(4 * expected[3 * v]);
        }
        int n = ref.landmarks().size(), i = 0;
        double[] a = new double[3 * n], b = new double[3 * n];
        for (int v : ref.landmarks().values()) {
            for (int k = 0; k < 3; k++) {
                a[3 * i + k] = expected[3 * v + k];
                b[3 * i + k] = r.positions()[3 * v + k];
            }
            i++;
        }
        ScaledRigid frame = Umeyama.estimate(a, b);
        double[] e = frame.applyAll(expected);
        double sum = 0, landmarkMax = 0;
        for (int v = 0; v < p.length / 3; v++) {
            double d2 = 0;
            for (int k = 0; k < 3; k++) d2 += (e[3 * v + k] - r.positions()[3 * v + k]) * (e[3 * v + k] - r.positions()[3 * v + k]);
            sum += d2;
        }
        for (int v : ref.landmarks().values()) {
            for (int k = 0; k < 3; k++) landmarkMax = Math.max(landmarkMax, Math.abs(e[3 * v + k] - r.positions()[3 * v + k]));
        }
        double rms = Math.sqrt(sum / (p.length / 3));
        double faceSum = 0;
        int faceCount = 0;
        for (FaceRegion reg : FaceRegion.values()) {
            for (int v : ref.region(reg)) {
                for (int k = 0; k < 3; k++) faceSum += (e[3 * v + k] - r.positions()[3 * v + k]) * (e[3 * v + k] - r.positions()[3 * v
                        + k]);
                faceCount++;
            }
        }
        double faceRms = Math.sqrt(faceSum / faceCount);
        System.out.println("bump: RMS vertex error " + rms + " whole head, " + faceRms + " face regions");
        assertTrue(faceRms < BUMP_RMS, "RMS vertex error on the face " + faceRms);
        assertTrue(landmarkMax < LANDMARKS, "landmark error " + landmarkMax);
    }

    @Test
    void badScansGiveOneLineReasons() {
        Map<String, double[]> lm = new LinkedHashMap<>();
        Mesh scan = scan(1.0, 0, lm);
        ScanAligner al = new ScanAligner(ref, ScanAligner.DEFAULT_LAMBDA);
        Map<String, double[]> few = new LinkedHashMap<>();
        few.put("prn", lm.get("prn"));
        assertEquals("needs at least 5 landmarks, got 1", assertThrows(IllegalArgumentException.class, () -> al.align(scan,
                few)).getMessage());
        Map<String, double[]> unknown = new LinkedHashMap<>(lm);
        unknown.put("zz", new double[] {0, 0, 0});
        assertTrue(assertThrows(IllegalArgumentException.class, () -> al.align(scan,
                unknown)).getMessage().startsWith("unknown landmark zz"));
        Mesh nan = scan.copy();
        nan.positions()[5] = Double.NaN;
        assertEquals("the scan has NaN or infinite coordinates", assertThrows(IllegalArgumentException.class, () -> al.align(nan,
                lm)).getMessage());
    }
}
