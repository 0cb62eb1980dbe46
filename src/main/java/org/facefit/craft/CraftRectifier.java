package org.facefit.craft;

import java.util.EnumMap;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.PcaSpace;
import org.facefit.facespace.ReferenceModel;

/**
 * The three pulling modes of the paper's §3.2 on the two-level face space (Fig. 2), applied to the
 * Laplacian result x of a pull, with "before" the face at the start of the drag and r the working
 * region ({@link #regionOf}):
 * <ul>
 * <li>{@link PullMode#WORKING_REGION}: F_r = the projection of x's region r into r's PCA space; the
 * face is "before" with region r replaced by F_r, faded in by the weights of r's support
 * ({@link ReferenceModel#regionWeights}: 1 on r, falling smoothly to 0 at the support's edge, exactly
 * "before" beyond it).</li>
 * <li>{@link PullMode#REGIONAL}: G = the global fit ({@link HierarchyFit}) to x with r replaced by
 * F_r; region r becomes F_r/2 + G_r/2, faded in the same way; nothing outside r's support changes.</li>
 * <li>{@link PullMode#GLOBAL}: x with r faded to F_r is propagated up the hierarchy by the same fit,
 * and the result is G for the whole face: every region changes, and the face lies in the global
 * span (projection residual at round-off). FaceFit stops there: projecting G's regions back into
 * their own spaces (Zhang et al.'s downward pass) would leave the global span for a change below
 * the regional spaces' discarded variance.</li>
 * </ul>
 * Calling order: 1. {@link #begin} at the start of a drag, 2. {@link #apply} per step.
 */
public final class CraftRectifier {
    private final FaceSpace space;
    private final ReferenceModel reference;
    private final EnumMap<FaceRegion, HierarchyFit> fits = new EnumMap<>(FaceRegion.class);
    private FaceRegion region;
    private double[] weights;

    public CraftRectifier(FaceSpace space, ReferenceModel reference) {
        if (space.vertexCount() != reference.mesh().vertexCount()) throw new IllegalArgumentException("the face space has "
                + space.vertexCount() + " vertices, the reference face " + reference.mesh().vertexCount());
        this.space = space;
        this.reference = reference;
    }

    /** The working region of a handle: the curve's region, or the smallest region holding the vertex, or the nearest one. */
    public FaceRegion regionOf(PullHandle h, double[] positions) {
        if (h.onCurve()) return curveRegion(h.curve());
        FaceRegion best = null;
        int size = Integer.MAX_VALUE;
        for (FaceRegion r : FaceRegion.values()) {
            int[] vs = reference.region(r);
            if (vs.length < size && java.util.Arrays.binarySearch(vs, h.vertex()) >= 0) {
                best = r;
                size = vs.length;
            }
        }
        if (best != null) return best;
        double d = Double.POSITIVE_INFINITY;
        int v = h.vertex();
        for (FaceRegion r : FaceRegion.values()) {
            for (int u : reference.region(r)) {
                double dx = positions[3 * u] - positions[3 * v], dy = positions[3 * u + 1] - positions[3 * v + 1];
                double dz = positions[3 * u + 2] - positions[3 * v + 2];
                double e = dx * dx + dy * dy + dz * dz;
                if (e < d) {
                    d = e;
                    best = r;
                }
            }
        }
        return best;
    }

    /** The region a contour curve belongs to. */
    public static FaceRegion curveRegion(ContourCurve c) {
        return switch (c) {
            case LEFT_EYE, RIGHT_EYE -> FaceRegion.EYES;
            case LEFT_EYEBROW, RIGHT_EYEBROW -> FaceRegion.EYEBROWS;
            case NOSE -> FaceRegion.NOSE;
            case UPPER_LIP, LOWER_LIP -> FaceRegion.MOUTH;
            case FACE_BORDER -> FaceRegion.FACE_BORDER;
        };
    }

    /** Chooses the working region for the next steps (the global fit for it is factored once and kept). */
    public void begin(FaceRegion r) {
        region = r;
        weights = reference.regionWeights(r, space.region(r).vertices());
        fits.computeIfAbsent(r, k -> {
            HierarchyFit f = new HierarchyFit(space.global());
            f.precompute(reference.region(k));
            return f;
        });
    }

    /** The working region. */
    public FaceRegion region() { return region; }

    /** F_r: x with region r replaced exactly by its regional projection (no fade). */
    public double[] regionalProjection(double[] x) {
        return space.region(region).projectFace(x);
    }

    /** The face after a pull step in {@code mode} (a new array; {@code before} and {@code x} are not changed). */
    public double[] apply(PullMode mode, double[] before, double[] x) {
        if (mode == PullMode.NONE) return x.clone();
        PcaSpace rs = space.region(region);
        double[] fr = rs.reconstruct(rs.project(x));
        switch (mode) {
            case WORKING_REGION -> {
                double[] out = before.clone();
                rs.blend(fr, weights, out);
                return out;
            }
            case REGIONAL -> {
                double[] y = x.clone();
                rs.scatter(fr, y);
                double[] gr = rs.gather(fits.get(region).fit(y));
                for (int j = 0; j < fr.length; j++) fr[j] = 0.5 * (fr[j] + gr[j]);
                double[] out = before.clone();
                rs.blend(fr, weights, out);
                return out;
            }
            default -> {
                double[] y = x.clone();
                rs.blend(fr, weights, y);
                return fits.get(region).fit(y);
            }
        }
    }
}
