package org.facefit.fit;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.facefit.correspond.HeadLandmarks;
import org.facefit.mesh.Mesh;

/**
 * Scales the generic head to a range scan (FaceFit paper §3: "the range data … are used to scale the
 * generic head"): an initial similarity from landmarks (Umeyama 1991 on head landmark vertices and
 * the same landmarks in the scan), or from bounding boxes when no scan landmarks are known, then
 * {@link Icp} from the head's vertices to the scan's points — similarity, optionally followed by a
 * per-axis scale along the head's width, height and depth.
 *
 * <p>Units: the head is in its own units (decimetres for the embedded head), the scan in mm;
 * {@code unitMm} (100) converts. The transform maps head units to scan mm; the fitted mesh is the
 * head moved onto the scan and expressed again in head units.
 */
public final class HeadScanFit {
    private HeadScanFit() {
    }

    /**
     * @param initial        the starting transform (head units → scan mm)
     * @param transform      the final transform (head units → scan mm)
     * @param residuals      nearest-point distances (mm) of the head vertices after the fit
     * @param initialisation "landmarks (N)" or "bounding boxes"
     * @param fitted         a copy of the head with the transform applied, in head units
     */
    public record Result(ScaledRigid initial, ScaledRigid transform, Residuals residuals, int iterations,
                         String initialisation, Mesh fitted) {
    }

    /**
     * The similarity taking head landmark vertices onto scan landmarks, over the names both maps
     * share (at least 3 needed).
     */
    public static ScaledRigid initialFromLandmarks(Mesh head, Map<String, Integer> headIds,
            Map<String, double[]> scanLandmarks, double unitMm) {
        List<String> names = new ArrayList<>();
        for (String k : headIds.keySet()) if (scanLandmarks.containsKey(k)) names.add(k);
        if (names.size() < 3) throw new IllegalArgumentException(
                "need at least 3 landmarks shared by the head and the scan, have " + names.size());
        double[] src = new double[3 * names.size()], dst = new double[3 * names.size()];
        for (int i = 0; i < names.size(); i++) {
            int v = headIds.get(names.get(i));
            src[3 * i] = head.x(v);
            src[3 * i + 1] = head.y(v);
            src[3 * i + 2] = head.z(v);
            System.arraycopy(scanLandmarks.get(names.get(i)), 0, dst, 3 * i, 3);
        }
        return Umeyama.estimate(src, dst);
    }

    /**
     * A similarity matching bounding boxes: centres coincide, scale = geometric mean of the width and
     * height ratios (the scan's depth may lack the back of the head), no rotation — the scanner
     * frame, like the head's, has +y up and +z out of the face.
     */
    public static ScaledRigid initialFromBounds(double[] headPoints, double[] scanPoints) {
        double[] hb = bounds(headPoints), sb = bounds(scanPoints);
        double s = Math.sqrt(((sb[3] - sb[0]) / (hb[3] - hb[0])) * ((sb[4] - sb[1]) / (hb[4] - hb[1])));
        double[] t = new double[3];
        for (int a = 0; a < 3; a++) t[a] = (sb[a] + sb[a + 3]) / 2 - s * (hb[a] + hb[a + 3]) / 2;
        return ScaledRigid.similarity(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}, s, t);
    }

    private static double[] bounds(double[] p) {
        double[] b = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (int i = 0; i < p.length; i++) {
            b[i % 3] = Math.min(b[i % 3], p[i]);
            b[3 + i % 3] = Math.max(b[3 + i % 3], p[i]);
        }
        return b;
    }

    /**
     * Fits the head to the scan points.
     *
     * @param head          the embedded head (its landmark vertices are {@link HeadLandmarks#embedded()})
     * @param scanLandmarks name → scan position (mm), or null/empty to start from bounding boxes
     * @param anisotropic   after the similarity ICP, also fit a scale per head axis
     */
    public static Result fit(Mesh head, double[] scanPoints, Map<String, double[]> scanLandmarks, boolean anisotropic,
                             Icp.Config config, double unitMm) {
        ScaledRigid init;
        String how;
        if (scanLandmarks != null && !scanLandmarks.isEmpty()) {
            Map<String, Integer> headIds = HeadLandmarks.embedded().all();
            init = initialFromLandmarks(head, headIds, scanLandmarks, unitMm);
            long shared = headIds.keySet().stream().filter(scanLandmarks::containsKey).count();
            how = "landmarks (" + shared + ")";
        } else {
            init = initialFromBounds(head.positions(), scanPoints);
            how = "bounding boxes";
        }
        Icp icp = new Icp(scanPoints, config.withMode(Icp.Mode.SIMILARITY));
        Icp.Result r = icp.align(head.positions(), init);
        int iterations = r.iterations();
        if (anisotropic) {
            r = new Icp(scanPoints, config.withMode(Icp.Mode.ANISOTROPIC)).align(head.positions(), r.transform());
            iterations += r.iterations();
        }
        Mesh fitted = head.copy();
        double[] p = fitted.positions();
        for (int i = 0; i < p.length; i += 3) {
            r.transform().apply(p, i, p, i);
            p[i] /= unitMm;
            p[i + 1] /= unitMm;
            p[i + 2] /= unitMm;
        }
        fitted.markPositionsChanged();
        return new Result(init, r.transform(), r.residuals(), iterations, how, fitted);
    }
}
