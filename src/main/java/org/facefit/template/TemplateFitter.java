package org.facefit.template;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.facefit.curve.CurveFrame;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.joml.Vector3d;
import org.joml.Vector3dc;

/**
 * Fits a {@link FeatureTemplate} (FaceFit paper §4.4, Eq. 2) to contour points: its frame, its
 * half-width L and the heights (w_i, h_i) of every curve.
 *
 * <p>Calling order: 1. build a template (any frame and L); 2. gather ordered points per curve (from
 * mesh vertex ids with {@link #points(Mesh, int[])}, or split a closed contour at its corners with
 * {@link #splitClosedContour}); 3. {@link #fit}. The template is written in place.
 *
 * <p>Method.
 * <ol>
 *   <li>Initial frame: with two corners given, centre = their midpoint, x from the first to the
 *       second corner, L = half their distance; without, x = the principal axis of all points
 *       (oriented along the hint's x), L = half the points' extent along it, centre = the middle of
 *       that extent. Y and Z follow from the out-of-face hint ({@link CurveFrame#fromXAxis}).</li>
 *   <li>Given frame and L, w and h of each curve are LINEAR least squares: for a point with local
 *       coordinates (a, b, c) and φ = 1 − (a/L)², minimise Σ (b − wφ)² + (c − hφ)², i.e.
 *       w = Σφb / Σφ², h = Σφc / Σφ² (the "vertical" residual with t = a, since x = t in Eq. 2).</li>
 *   <li>Refinement (without corners, or with {@link #cornersFixed(boolean) cornersFixed(false)}):
 *       Levenberg–Marquardt over (L, centre, rotations about the frame's y and z) on the
 *       same residuals with (w, h) eliminated (variable projection); numerical Jacobian. The
 *       rotation about the frame's own x is a gauge (see {@link CurveFrame}) and stays as the hint
 *       fixes it.</li>
 *   <li>For a {@link MouthTemplate} with upper1/upper2 points, the philtrum peak fraction a is set
 *       from the innermost points of those two curves.</li>
 * </ol>
 */
public final class TemplateFitter {
    /** Levenberg–Marquardt iterations at most. */
    public static final int DEFAULT_ITERATIONS = 40;
    /** Stop when the cost decreases by less than this fraction. */
    public static final double COST_TOL = 1e-15;

    /** The outcome: RMS of the point-to-curve (closest point) distances, LM iterations used. */
    public record Result(double rmsDistance, double maxDistance, int iterations) {}

    /** Two halves of a closed contour, each ordered from the first corner to the second, corners included. */
    public record Halves(int[] upper, int[] lower) {}

    private int iterations = DEFAULT_ITERATIONS;
    private boolean cornersFixed = true;

    /**
     * Whether given corners are hard (default): the frame's centre, x axis and L come from them
     * and only (w, h) are fitted, so every complete curve ends exactly at the corners. With
     * {@code false} the corners only start the refinement (real contours are not exact parabolas,
     * and a free L may drift away from the corners to fit the middle better).
     */
    public TemplateFitter cornersFixed(boolean fixed) {
        this.cornersFixed = fixed;
        return this;
    }

    /** Sets the LM iteration cap (0 = linear fit on the initial frame only). */
    public TemplateFitter iterations(int n) {
        if (n < 0) throw new IllegalArgumentException("iterations must be ≥ 0");
        this.iterations = n;
        return this;
    }

    /** Positions of the given vertices: #N by 3, flat. */
    public static double[] points(Mesh mesh, int[] vertices) {
        double[] p = mesh.positions();
        double[] out = new double[3 * vertices.length];
        for (int i = 0; i < vertices.length; i++) System.arraycopy(p, 3 * vertices[i], out, 3 * i, 3);
        return out;
    }

    /**
     * Splits a closed contour (e.g. a boundary loop) at two corner vertices into two chains, each
     * running from {@code cornerA} to {@code cornerB} with both corners included; the chain whose
     * mean lies further along {@code up} is the upper one.
     */
    public static Halves splitClosedContour(Mesh mesh, int[] loop, int cornerA, int cornerB, Vector3dc up) {
        int ia = -1, ib = -1;
        for (int i = 0; i < loop.length; i++) {
            if (loop[i] == cornerA) ia = i;
            if (loop[i] == cornerB) ib = i;
        }
        if (ia < 0 || ib < 0) throw new IllegalArgumentException("corner vertex " + (ia < 0 ? cornerA : cornerB)
                + " is not on the contour");
        if (ia == ib) throw new IllegalArgumentException("the two corners are the same vertex " + cornerA);
        int n = loop.length;
        List<Integer> forward = new ArrayList<>(), backward = new ArrayList<>();
        for (int i = ia; ; i = (i + 1) % n) { forward.add(loop[i]); if (i == ib) break; }
        for (int i = ia; ; i = (i - 1 + n) % n) { backward.add(loop[i]); if (i == ib) break; }
        int[] f = forward.stream().mapToInt(Integer::intValue).toArray();
        int[] b = backward.stream().mapToInt(Integer::intValue).toArray();
        return meanAlong(mesh, f, up) >= meanAlong(mesh, b, up) ? new Halves(f, b) : new Halves(b, f);
    }

    /**
     * Finds the boundary loop through both corners (a mouth or eye opening of the generic head) and
     * splits it there, as {@link #splitClosedContour}.
     *
     * @throws IllegalArgumentException if no boundary loop holds both corners
     */
    public static Halves splitBoundaryLoop(Mesh mesh, MeshTopology topo, int cornerA, int cornerB, Vector3dc up) {
        for (int[] loop : topo.boundaryLoops()) {
            boolean a = false, b = false;
            for (int v : loop) { a |= v == cornerA; b |= v == cornerB; }
            if (a && b) return splitClosedContour(mesh, loop, cornerA, cornerB, up);
        }
        throw new IllegalArgumentException("no boundary loop passes through both vertices " + cornerA + " and " + cornerB);
    }

    /** The upper lip's outline split at the philtrum: corner A to the right peak, the left peak to corner B. */
    public record Philtrum(int[] upper1, int[] upper2) {}

    /**
     * Splits the upper half of the lips' outline (a chain from corner A to corner B, as
     * {@link #splitClosedContour} gives it) at the philtrum (FaceFit paper §4.4, Fig. 6): on each
     * side of the midpoint between the corners (along A→B) the vertex highest along {@code up} is
     * that side's peak of Cupid's bow; upper1 runs from A to the first peak, upper2 from the second
     * peak to B, and the dip between the peaks belongs to neither. Chains of fewer than 4 vertices,
     * or without a vertex on one side, split at their middle vertex (both halves hold it).
     */
    public static Philtrum splitAtPhiltrum(Mesh mesh, int[] upper, Vector3dc up) {
        int n = upper.length;
        int a = upper[0], b = upper[n - 1];
        double ax = mesh.x(b) - mesh.x(a), ay = mesh.y(b) - mesh.y(a), az = mesh.z(b) - mesh.z(a);
        double mid = 0.5 * (along(mesh, a, ax, ay, az) + along(mesh, b, ax, ay, az));
        int pr = -1, pl = -1;
        for (int i = 1; i < n - 1; i++) {
            int v = upper[i];
            double s = along(mesh, v, ax, ay, az), hgt = along(mesh, v, up.x(), up.y(), up.z());
            if (s < mid && (pr < 0 || hgt > along(mesh, upper[pr], up.x(), up.y(), up.z()))) pr = i;
            if (s >= mid && (pl < 0 || hgt > along(mesh, upper[pl], up.x(), up.y(), up.z()))) pl = i;
        }
        if (n < 4 || pr < 0 || pl < 0 || pr >= pl) pr = pl = n / 2;
        return new Philtrum(Arrays.copyOfRange(upper, 0, pr + 1), Arrays.copyOfRange(upper, pl, n));
    }

    private static double along(Mesh mesh, int v, double dx, double dy, double dz) {
        return mesh.x(v) * dx + mesh.y(v) * dy + mesh.z(v) * dz;
    }

    private static double meanAlong(Mesh mesh, int[] vs, Vector3dc d) {
        double s = 0;
        for (int v : vs) s += mesh.x(v) * d.x() + mesh.y(v) * d.y() + mesh.z(v) * d.z();
        return s / vs.length;
    }

    /**
     * Fits the template to the points with two known corners (world, 3 each; x runs from A to B);
     * see {@link #cornersFixed(boolean)}.
     *
     * @param pointsPerCurve curve name → #N by 3 world points (curves without points keep their w, h)
     * @param outHint        out of the face (fixes the rotation about x)
     */
    public Result fit(FeatureTemplate template, Map<String, double[]> pointsPerCurve, double[] cornerA, double[] cornerB,
            Vector3dc outHint) {
        Objects.requireNonNull(cornerA, "cornerA");
        Objects.requireNonNull(cornerB, "cornerB");
        Vector3d a = new Vector3d(cornerA[0], cornerA[1], cornerA[2]), b = new Vector3d(cornerB[0], cornerB[1], cornerB[2]);
        Vector3d x = new Vector3d(b).sub(a);
        double l = 0.5 * x.length();
        if (!(l > 0)) throw new IllegalArgumentException("template corners coincide");
        Vector3d c = new Vector3d(a).add(b).mul(0.5);
        return FrameFit.run(template, pointsPerCurve, CurveFrame.fromXAxis(c, x, outHint), l, outHint, !cornersFixed ? iterations : 0);
    }

    /**
     * Fits the template to the points without corners: the initial frame comes from the points'
     * principal axis, oriented along {@code xHint}.
     */
    public Result fit(FeatureTemplate template, Map<String, double[]> pointsPerCurve, Vector3dc xHint, Vector3dc outHint) {
        double[] all = concat(template, pointsPerCurve);
        int n = all.length / 3;
        if (n < 3) throw new IllegalArgumentException("template fit needs at least 3 points, got " + n);
        Vector3d mean = new Vector3d();
        for (int i = 0; i < n; i++) mean.add(all[3 * i], all[3 * i + 1], all[3 * i + 2]);
        mean.div(n);
        double[][] cov = new double[3][3];
        for (int i = 0; i < n; i++) {
            double[] d = {all[3 * i] - mean.x, all[3 * i + 1] - mean.y, all[3 * i + 2] - mean.z};
            for (int r = 0; r < 3; r++) for (int s = 0; s < 3; s++) cov[r][s] += d[r] * d[s];
        }
        // principal axis by power iteration, started from the hint (the width dominates a feature)
        Vector3d x = new Vector3d(xHint).normalize();
        for (int it = 0; it < 200; it++) {
            Vector3d y = new Vector3d(cov[0][0] * x.x + cov[0][1] * x.y + cov[0][2] * x.z,
                    cov[1][0] * x.x + cov[1][1] * x.y + cov[1][2] * x.z,
                    cov[2][0] * x.x + cov[2][1] * x.y + cov[2][2] * x.z);
            if (y.length() == 0) throw new IllegalArgumentException("template points are all the same point");
            y.normalize();
            if (y.distance(x) < 1e-15) { x = y; break; }
            x = y;
        }
        if (x.dot(xHint) < 0) x.negate();
        double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < n; i++) {
            double s = (all[3 * i] - mean.x) * x.x + (all[3 * i + 1] - mean.y) * x.y + (all[3 * i + 2] - mean.z) * x.z;
            lo = Math.min(lo, s);
            hi = Math.max(hi, s);
        }
        Vector3d c = new Vector3d(x).mul(0.5 * (lo + hi)).add(mean);
        return FrameFit.run(template, pointsPerCurve, CurveFrame.fromXAxis(c, x, outHint), 0.5 * (hi - lo), outHint, iterations);
    }

    /** All points of all curves, #N by 3; checks the curve names and the lengths. */
    static double[] concat(FeatureTemplate t, Map<String, double[]> ppc) {
        int total = 0;
        for (Map.Entry<String, double[]> e : ppc.entrySet()) {
            t.curve(e.getKey()); // validates the name
            if (e.getValue().length % 3 != 0) throw new IllegalArgumentException("points of curve " + e.getKey() + " are not #N by 3");
            total += e.getValue().length;
        }
        double[] all = new double[total];
        int o = 0;
        for (double[] p : ppc.values()) { System.arraycopy(p, 0, all, o, p.length); o += p.length; }
        return all;
    }
}
