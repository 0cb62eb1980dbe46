package org.facefit.craft;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.deform.RegionOfInterest;
import org.facefit.facespace.ContourCurve;

/**
 * One drag of a pull (§3.1): the segment of interest by peeling, the surface region of interest,
 * the Eq. 2 system factored once, then one solve per drag step, rectified by the chosen mode
 * (§3.2). {@link CraftSession} owns these; tests and benchmarks drive them directly.
 *
 * <p>Set-up ({@link #PullDrag}, the "start of a drag"): the ROI is the geodesic ball (edge-path
 * length) of radius {@link CraftOptions#curveRoiRadius} (curve) or {@link CraftOptions#vertexRoiRadius}
 * (pulling anywhere) around the grabbed vertex; its border ring stays fixed. The C1 constraints are
 * every chain vertex of the pulled curve inside the ROI (pulling anywhere: the grabbed vertex
 * alone); in a step with pull D, chain vertex i's target is v'_i = v_i + w_i D with the peeling
 * weight w_i of {@link SegmentOfInterest} (0 beyond the segment: those vertices are held), so the
 * matrix of Eq. 2 does not change while the segment grows, and one factorisation serves the drag.
 * The landmarks among the C1 vertices carry the FAE terms of Eq. 1 ({@link AnthropometricTargets}):
 * a landmark's weight W is split into (1 − α)W for its C1 target and αW for its FAE targets, each
 * faded by its peeling weight w and by f = min(1, ‖D‖ / (h_0 / 4)) (target v' + f·w·(t − v')), so the
 * matrix is the same with or without FAE, a landmark off the moving segment is not disturbed, and
 * a click without a pull changes nothing.
 *
 * <p>A step ({@link #step}): β from the previous step's raw result ({@link DifferentialCoordinates}),
 * the C1 and FAE right-hand side, one solve ({@link LaplacianSystem}), then the mode's rectification
 * ({@link CraftRectifier}). Steps are absolute: D is the total pull since the drag began.
 */
public final class PullDrag implements CraftDrag {
    /** FAE fades in over this share of h_0 of pull distance. */
    static final double FAE_FADE = 0.25;
    private final PullHandle handle;
    private final PullMode mode;
    private final double[] before;
    private final RegionOfInterest roi;
    private final SegmentOfInterest soi;
    private final int[] constrained;
    private final int[] chainPos;          // chain position of each constrained vertex (−1 pulling anywhere)
    private final double weight, faeShare, segmentStart;
    private final AnthropometricTargets fae;
    private final int[][] termsOf;         // per constrained vertex, its FAE term indices
    private final LaplacianSystem system = new LaplacianSystem();
    private final DifferentialCoordinates delta;
    private final CraftRectifier rectifier;
    private double[] estimate, result, beta, rhs;
    private double[] c1Targets, faeTargets;
    private double[] pull = new double[3];

    /**
     * Starts a drag on {@code positions} (the face before the pull; copied).
     *
     * @param rectifier the face space's modes, or null (then only {@link PullMode#NONE})
     */
    public PullDrag(CraftFace face, double[] positions, PullHandle handle, PullMode mode, CraftOptions options, ConstraintSet norms,
            CraftRectifier rectifier) {
        if (mode != PullMode.NONE && rectifier == null) throw new IllegalArgumentException("mode " + mode.id()
                + " needs a face space in the face's topology");
        int n = face.mesh().vertexCount();
        if (handle.vertex() < 0 || handle.vertex() >= n) throw new IllegalArgumentException("vertex " + handle.vertex()
                + " is not one of the face's " + n + " vertices");
        this.handle = handle;
        this.mode = mode;
        this.before = positions.clone();
        this.rectifier = rectifier;
        double radius = handle.onCurve() ? options.curveRoiRadius() : options.vertexRoiRadius();
        roi = RegionOfInterest.geodesic(meshAt(face, before), face.topology(), new int[] {handle.vertex()}, radius);
        boolean[] fixed = new boolean[n];
        for (int v : roi.fixed()) fixed[v] = true;
        List<Integer> cv = new ArrayList<>(), cp = new ArrayList<>();
        if (handle.onCurve()) {
            ContourCurve c = handle.curve();
            int[] chain = face.curve(c);
            soi = new SegmentOfInterest(chain, c.closed(), handle.curveIndex(), before, options.segmentStart(), options.peelRate(),
                    options.segmentShare() * radius);
            for (int i = 0; i < chain.length; i++) {
                if (roi.contains(chain[i]) && !fixed[chain[i]] && !cv.contains(chain[i])) {
                    cv.add(chain[i]);
                    cp.add(i);
                }
            }
        } else {
            soi = null;
            cv.add(handle.vertex());
            cp.add(-1);
        }
        constrained = cv.stream().mapToInt(Integer::intValue).toArray();
        chainPos = cp.stream().mapToInt(Integer::intValue).toArray();
        weight = options.constraintWeight();
        faeShare = options.faeShare();
        segmentStart = options.segmentStart();
        fae = norms == null || faeShare == 0 ? AnthropometricTargets.none()
                : AnthropometricTargets.of(norms, face.landmarks(), constrained);
        termsOf = new int[constrained.length][];
        for (int c = 0; c < constrained.length; c++) {
            final int v = constrained[c];
            List<AnthropometricTargets.Term> ts = fae.terms();
            termsOf[c] = java.util.stream.IntStream.range(0, ts.size()).filter(k -> ts.get(k).vertex() == v).toArray();
        }
        double[] w = new double[constrained.length];
        Arrays.fill(w, weight);
        system.precompute(before, face.topology(), roi, constrained, w);
        delta = new DifferentialCoordinates(face.topology(), face.mesh().triangles(), system.rows(), before);
        if (rectifier != null && mode != PullMode.NONE) rectifier.begin(rectifier.regionOf(handle, before));
        estimate = before.clone();
        result = before.clone();
        beta = new double[3 * system.rows().length];
        rhs = new double[3 * constrained.length];
        c1Targets = new double[3 * constrained.length];
        faeTargets = new double[3 * fae.terms().size()];
    }

    private static org.facefit.mesh.Mesh meshAt(CraftFace face, double[] positions) {
        return org.facefit.mesh.Mesh.of(positions, face.mesh().triangles());
    }

    /** The grabbed handle. */
    @Override
    public PullHandle handle() { return handle; }

    @Override
    public PullMode mode() { return mode; }

    /**
     * One drag step: the face for a total pull {@code d} (x y z, mesh units) of the grabbed point since
     * the drag began (a new array).
     */
    @Override
    public double[] step(double[] d) {
        for (double x : d) if (!Double.isFinite(x)) throw new IllegalArgumentException("the pull has a non-finite component");
        pull = d.clone();
        double len = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        double[] t = new double[3], pulled = new double[3];
        double fade = Math.min(1, len / (FAE_FADE * segmentStart));
        for (int c = 0; c < constrained.length; c++) {
            int v = constrained[c];
            double wi = chainPos[c] < 0 ? 1 : soi.weight(chainPos[c], len);
            for (int k = 0; k < 3; k++) pulled[k] = before[3 * v + k] + wi * d[k];
            System.arraycopy(pulled, 0, c1Targets, 3 * c, 3);
            int[] ts = termsOf[c];
            double sum = 0;
            for (int k : ts) sum += fae.terms().get(k).relativeWeight();
            double share = ts.length == 0 ? 0 : faeShare;
            for (int k = 0; k < 3; k++) rhs[3 * c + k] = (1 - share) * weight * pulled[k];
            for (int k : ts) {
                AnthropometricTargets.Term term = fae.terms().get(k);
                AnthropometricTargets.target(term, before, pulled, t);
                System.arraycopy(t, 0, faeTargets, 3 * k, 3);
                double a = share * weight * term.relativeWeight() / sum;
                for (int q = 0; q < 3; q++) rhs[3 * c + q] += a * (pulled[q] + fade * wi * (t[q] - pulled[q]));
            }
        }
        delta.beta(estimate, beta);
        double[] x = before.clone();
        system.solve(beta, rhs, x);
        estimate = x;
        result = rectifier == null || mode == PullMode.NONE ? x.clone() : rectifier.apply(mode, before, x);
        return result.clone();
    }

    /** The face at the start of the drag (a copy). */
    @Override
    public double[] before() { return before.clone(); }

    /** The result of the last step (a copy; the face before the drag when no step was made). */
    public double[] result() { return result.clone(); }

    /** The last step's Laplacian result before the mode's rectification (a copy). */
    public double[] raw() { return estimate.clone(); }

    /** The last step's total pull (a copy). */
    @Override
    public double[] pull() { return pull.clone(); }

    /** The surface region of interest. */
    public RegionOfInterest roi() { return roi; }

    /** The segment of interest, or null when pulling anywhere. */
    public SegmentOfInterest segment() { return soi; }

    /** The C1 (SOI constraint) vertices. */
    public int[] constrained() { return constrained.clone(); }

    /** The last step's C1 targets v', x y z per {@link #constrained} vertex (a copy). */
    public double[] constraintTargets() { return c1Targets.clone(); }

    /** The FAE terms of this drag. */
    public AnthropometricTargets fae() { return fae; }

    /** The last step's FAE target positions, x y z per term (a copy). */
    public double[] faeTargets() { return faeTargets.clone(); }

    /** The working region of the modes, or null in {@link PullMode#NONE}. */
    public org.facefit.facespace.FaceRegion region() {
        return rectifier == null || mode == PullMode.NONE ? null : rectifier.region();
    }

    /** Nonzeros of the Eq. 2 factor (for benchmarks). */
    public long factorNonZeros() { return system.factorNonZeros(); }
}
