package org.facefit.craft;

import java.util.Arrays;

/**
 * The segment of interest (SOI) of a pulled contour curve, found by peeling as in FiberMesh
 * (Nealen et al. 2007, §4: "the further the user pulls, the more of the curve follows"), which the
 * paper's §3.1 uses to decide which part of the curve a pull moves.
 *
 * <p>The rule: with D the pull (the grabbed point's displacement) and s_i the arc length along the
 * chain from the grabbed point to chain vertex i (on a closed curve the shorter way round), the
 * segment's half-length is h = min(h_max, h_0 + k·‖D‖) (h_0 = {@link CraftOptions#segmentStart},
 * k = {@link CraftOptions#peelRate}, h_max = {@link CraftOptions#segmentShare} × the ROI radius), and
 * chain vertex i is moved by w(s_i/h)·D with the profile w(t) = (1 − t²)² for t &lt; 1, 0 beyond:
 * 1 at the grabbed point, with zero slope there and at the segment's ends, so the moved curve joins
 * the still part of the curve without a kink. FiberMesh deforms the curve by a curve Laplacian with
 * the segment's ends fixed; the quartic profile is the smooth bump that such a solve gives on an
 * evenly sampled chain, evaluated in closed form. The arc lengths are taken on the face at the
 * start of the drag and kept for the drag.
 */
public final class SegmentOfInterest {
    private final int[] chain;
    private final double[] arc;
    private final double start, rate, longest;

    /**
     * @param chain     the curve's vertex chain
     * @param closed    whether the chain is a loop
     * @param picked    the grabbed position in the chain
     * @param positions the face at the start of the drag, #V by 3
     */
    public SegmentOfInterest(int[] chain, boolean closed, int picked, double[] positions, double start, double rate, double longest) {
        if (picked < 0 || picked >= chain.length) throw new IllegalArgumentException("curve point " + picked + " is not one of the chain's "
                + chain.length + " points");
        this.chain = chain.clone();
        this.start = start;
        this.rate = rate;
        this.longest = Math.max(start, longest);
        int n = chain.length;
        double[] along = new double[n];
        for (int i = 1; i < n; i++) along[i] = along[i - 1] + dist(positions, chain[i - 1], chain[i]);
        double total = along[n - 1] + (closed ? dist(positions, chain[n - 1], chain[0]) : 0);
        arc = new double[n];
        for (int i = 0; i < n; i++) {
            double d = Math.abs(along[i] - along[picked]);
            arc[i] = closed ? Math.min(d, total - d) : d;
        }
    }

    private static double dist(double[] p, int a, int b) {
        double dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /** The chain (a copy). */
    public int[] chain() { return chain.clone(); }

    /** Arc length from the grabbed point to chain vertex i. */
    public double arcLength(int i) { return arc[i]; }

    /** The half-length h for a pull of length {@code pull}. */
    public double halfLength(double pull) {
        return Math.min(longest, start + rate * pull);
    }

    /** The profile w(t) = (1 − t²)² for t in [0, 1), 0 beyond. */
    public static double profile(double t) {
        if (t >= 1) return 0;
        double u = 1 - t * t;
        return u * u;
    }

    /** The share w(s_i/h) of the pull that chain vertex i takes, for a pull of length {@code pull}. */
    public double weight(int i, double pull) {
        return profile(arc[i] / halfLength(pull));
    }

    /** The chain positions (indices into the chain) on the segment for a pull of length {@code pull}. */
    public int[] segment(double pull) {
        double h = halfLength(pull);
        return java.util.stream.IntStream.range(0, chain.length).filter(i -> arc[i] < h).toArray();
    }

    @Override
    public String toString() {
        return "SegmentOfInterest" + Arrays.toString(chain);
    }
}
