package org.facefit.facespace;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.facefit.fit.ScaledRigid;
import org.facefit.fit.Umeyama;
import org.facefit.mesh.Mesh;

/**
 * Brings a face scan of any topology into the reference topology, as the paper's §2 aligns its
 * dataset: (1) the similarity that best maps the scan's landmarks onto the reference's (Umeyama);
 * (2) a regularised thin-plate RBF warp of the reference onto the similarity-mapped scan, the
 * landmarks as centres ({@link ThinPlateWarp}); (3) every warped reference vertex projected to its
 * closest point on the scan ({@link SurfaceProjector}). The result has the reference's vertices and
 * the scan's shape, in the reference frame with the scan's own size (the similarity's scale undone
 * about the landmarks' centroid, since size is shape).
 *
 * <p>Calling order: construct with the reference, then {@link #align} each scan.
 */
public final class ScanAligner {
    /** The default RBF regularisation λ (mesh units): landmarks still land within 1e-6, near-repeated centres are damped. */
    public static final double DEFAULT_LAMBDA = 1e-6;
    /** Fewest landmarks shared by scan and reference. */
    public static final int MIN_LANDMARKS = 5;

    /**
     * An aligned scan.
     *
     * @param positions     #V by 3 positions in the reference topology
     * @param landmarks     the landmark codes used (one per reference vertex)
     * @param meanResidual  mean distance (mesh units) from the warped reference vertices to the scan
     * @param maxResidual   largest such distance
     * @param scale         the scale of the landmark similarity (scan size relative to the reference: 1 / scale)
     */
    public record Result(double[] positions, List<String> landmarks, double meanResidual, double maxResidual, double scale) {
    }

    private final ReferenceModel reference;
    private final double lambda;

    public ScanAligner(ReferenceModel reference, double lambda) {
        this.reference = reference;
        this.lambda = lambda;
    }

    /**
     * Aligns one scan.
     *
     * @param scan      the scan mesh (any topology)
     * @param landmarks landmark code → position on the scan (scan units, same as the reference's)
     * @throws IllegalArgumentException with a one-line reason when the scan cannot be aligned
     */
    public Result align(Mesh scan, Map<String, double[]> landmarks) {
        for (double x : scan.positions()) {
            if (!Double.isFinite(x)) throw new IllegalArgumentException("the scan has NaN or infinite coordinates");
        }
        if (scan.triangleCount() == 0) throw new IllegalArgumentException("the scan has no triangles");
        List<String> codes = new ArrayList<>();
        Set<Integer> used = new HashSet<>();
        for (String code : landmarks.keySet()) {
            double[] p = landmarks.get(code);
            if (p == null || p.length != 3 || !Double.isFinite(p[0]) || !Double.isFinite(p[1]) || !Double.isFinite(p[2])) {
                throw new IllegalArgumentException("landmark " + code + " has no finite position");
            }
            if (!reference.landmarks().containsKey(code)) throw new IllegalArgumentException("unknown landmark " + code
                    + " (the reference has "
                    + String.join(", ", reference.landmarks().keySet()) + ")");
            // codes on one reference vertex (se = n, sto = sts) would repeat an RBF centre
            if (used.add(reference.landmarks().get(code))) codes.add(code);
        }
        if (codes.size() < MIN_LANDMARKS) throw new IllegalArgumentException("needs at least " + MIN_LANDMARKS + " landmarks, got "
                + codes.size());
        double[] ref = reference.mesh().positions();
        int n = codes.size();
        double[] src = new double[3 * n], dst = new double[3 * n];
        double[] centroid = new double[3];
        for (int i = 0; i < n; i++) {
            double[] p = landmarks.get(codes.get(i));
            int v = reference.landmarks().get(codes.get(i));
            for (int k = 0; k < 3; k++) {
                src[3 * i + k] = p[k];
                dst[3 * i + k] = ref[3 * v + k];
                centroid[k] += ref[3 * v + k] / n;
            }
        }
        ScaledRigid sim = Umeyama.estimate(src, dst);
        double scale = sim.meanScale();
        if (!(scale > 0) || !Double.isFinite(scale)) throw new IllegalArgumentException("the landmarks are degenerate (no similarity)");
        Mesh mapped = scan.copy();
        double[] mp = mapped.positions();
        for (int v = 0; v < mapped.vertexCount(); v++) sim.apply(mp, 3 * v, mp, 3 * v);
        double[] targets = sim.applyAll(src);
        ThinPlateWarp warp;
        try {
            warp = new ThinPlateWarp(dst, targets, lambda);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(e.getMessage());
        }
        SurfaceProjector projector = new SurfaceProjector(mapped);
        double[] out = new double[ref.length];
        double[] w = new double[3];
        double sum = 0, max = 0;
        int nv = ref.length / 3;
        for (int v = 0; v < nv; v++) {
            warp.apply(ref, 3 * v, w, 0);
            double d = projector.project(w, 0, out, 3 * v);
            sum += d;
            max = Math.max(max, d);
        }
        for (int v = 0; v < nv; v++) {
            for (int k = 0; k < 3; k++) out[3 * v + k] = centroid[k] + (out[3 * v + k] - centroid[k]) / scale;
        }
        return new Result(out, List.copyOf(codes), sum / nv / scale, max / scale, scale);
    }
}
