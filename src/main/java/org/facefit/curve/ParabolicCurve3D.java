package org.facefit.curve;

import java.util.Objects;

/**
 * One deformable 3D parabolic curve of the FaceFit paper, §4.4 Eq. 2, in a local {@link CurveFrame}:
 * <pre>
 *   x = t,   y = w (1 − (t/L)²),   z = h (1 − (t/L)²),   t ∈ [t0, t1] ⊆ [−L, L]
 * </pre>
 *
 * <p><b>Convention for L.</b> The paper calls L_M "the width of the mouth", yet Eq. 2 vanishes at
 * t = ±L_M. FaceFit takes {@code L} as the HALF-width: a complete curve runs from the corner at
 * t = −L to the corner at t = +L, both on the frame's x axis, and the feature is 2L wide.
 * {@code w} is the curve's height on the frame's XY plane (up in the face), {@code h} its height
 * on the XZ plane (out of the face), both reached at t = 0.
 *
 * <p>The parameter range is stored as fractions u0 ≤ u1 of L (t = u·L, −1 ≤ u0 ≤ u1 ≤ 1), so that
 * a partial curve keeps its share of the width when L changes.
 *
 * <p>Immutable; the {@code with…} methods return modified copies. Arc length is in closed form:
 * |C'(t)| = √(1 + k²t²) with k = 2√(w² + h²)/L².
 */
public final class ParabolicCurve3D {
    /** Relative accuracy of the arc-length inversion. */
    public static final double ARC_LENGTH_TOL = 1e-12;

    private final CurveFrame frame;
    private final double halfWidth, w, h, u0, u1;

    /**
     * @param frame     the local frame
     * @param halfWidth L &gt; 0
     * @param w         height in the XY plane
     * @param h         height in the XZ plane
     * @param u0        start of the range as a fraction of L, in [−1, 1]
     * @param u1        end of the range as a fraction of L, in [u0, 1]
     */
    public ParabolicCurve3D(CurveFrame frame, double halfWidth, double w, double h, double u0, double u1) {
        this.frame = Objects.requireNonNull(frame, "frame");
        if (!(halfWidth > 0) || !Double.isFinite(halfWidth)) throw new IllegalArgumentException(
                "curve half-width L must be positive and finite, got " + halfWidth);
        if (!Double.isFinite(w) || !Double.isFinite(h)) throw new IllegalArgumentException("curve heights w, h must be finite");
        if (!(u0 >= -1 && u0 <= u1 && u1 <= 1)) throw new IllegalArgumentException("curve range [" + u0 + ", " + u1
                + "] is not inside [-1, 1]");
        this.halfWidth = halfWidth;
        this.w = w;
        this.h = h;
        this.u0 = u0;
        this.u1 = u1;
    }

    /** A complete curve, corner to corner (t ∈ [−L, L]). */
    public static ParabolicCurve3D complete(CurveFrame frame, double halfWidth, double w, double h) {
        return new ParabolicCurve3D(frame, halfWidth, w, h, -1, 1);
    }

    public CurveFrame frame() { return frame; }
    /** L, the half-width (see the class comment). */
    public double halfWidth() { return halfWidth; }
    public double w() { return w; }
    public double h() { return h; }
    public double u0() { return u0; }
    public double u1() { return u1; }
    public double t0() { return u0 * halfWidth; }
    public double t1() { return u1 * halfWidth; }
    public boolean isComplete() { return u0 == -1 && u1 == 1; }

    public ParabolicCurve3D withFrame(CurveFrame f) { return new ParabolicCurve3D(f, halfWidth, w, h, u0, u1); }
    public ParabolicCurve3D withHalfWidth(double l) { return new ParabolicCurve3D(frame, l, w, h, u0, u1); }
    public ParabolicCurve3D withW(double v) { return new ParabolicCurve3D(frame, halfWidth, v, h, u0, u1); }
    public ParabolicCurve3D withH(double v) { return new ParabolicCurve3D(frame, halfWidth, w, v, u0, u1); }
    public ParabolicCurve3D withRange(double a, double b) { return new ParabolicCurve3D(frame, halfWidth, w, h, a, b); }

    /** φ(t) = 1 − (t/L)², the shape function shared by y and z. */
    public double shape(double t) {
        double r = t / halfWidth;
        return 1 - r * r;
    }

    /** The local point (t, wφ, hφ) into dest[off..off+2]. */
    public void localPoint(double t, double[] dest, int off) {
        double p = shape(t);
        dest[off] = t;
        dest[off + 1] = w * p;
        dest[off + 2] = h * p;
    }

    /** The world point at t into dest[off..off+2]; t outside [t0, t1] extrapolates Eq. 2. */
    public void point(double t, double[] dest, int off) {
        double p = shape(t);
        frame.toWorld(t, w * p, h * p, dest, off);
    }

    /** The world point at t, a fresh array of 3. */
    public double[] point(double t) {
        double[] d = new double[3];
        point(t, d, 0);
        return d;
    }

    /** dC/dt in world coordinates into dest[off..off+2]. */
    public void derivative(double t, double[] dest, int off) {
        double dp = -2 * t / (halfWidth * halfWidth);
        frame.directionToWorld(1, w * dp, h * dp, dest, off);
    }

    /** d²C/dt² in world coordinates (constant along the curve) into dest[off..off+2]. */
    public void secondDerivative(double t, double[] dest, int off) {
        double ddp = -2 / (halfWidth * halfWidth);
        frame.directionToWorld(0, w * ddp, h * ddp, dest, off);
    }

    private double k() {
        return 2 * Math.sqrt(w * w + h * h) / (halfWidth * halfWidth);
    }

    /** Antiderivative of |C'(t)| = √(1 + k²t²), zero at t = 0. */
    private static double primitive(double k, double t) {
        if (k == 0) return t;
        double kt = k * t;
        double s = Math.sqrt(1 + kt * kt);
        return 0.5 * (t * s + Math.log(kt + s) / k);
    }

    /** Arc length from t = a to t = b (negative if b &lt; a), closed form. */
    public double arcLength(double a, double b) {
        double k = k();
        return primitive(k, b) - primitive(k, a);
    }

    /** Arc length of the curve's range [t0, t1]. */
    public double arcLength() { return arcLength(t0(), t1()); }

    /**
     * The t at which the arc length from t0 equals {@code s} (clamped to [0, arcLength()]), by
     * Newton's method safeguarded with bisection.
     */
    public double parameterAtArcLength(double s) {
        double a = t0(), b = t1();
        double total = arcLength(a, b);
        if (s <= 0) return a;
        if (s >= total) return b;
        double k = k();
        double lo = a, hi = b;
        double t = a + (b - a) * s / total;
        for (int it = 0; it < 100; it++) {
            double f = arcLength(a, t) - s;
            if (Math.abs(f) <= ARC_LENGTH_TOL * Math.max(total, 1e-300)) break;
            if (f > 0) hi = t; else lo = t;
            double speed = Math.sqrt(1 + k * k * t * t);
            double next = t - f / speed;
            t = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
        }
        return t;
    }

    /** N ≥ 2 parameters equally spaced in arc length over [t0, t1], both ends included. */
    public double[] arcLengthParameters(int n) {
        if (n < 2) throw new IllegalArgumentException("arc-length sampling needs at least 2 points, got " + n);
        double total = arcLength();
        double[] t = new double[n];
        for (int i = 0; i < n; i++) t[i] = parameterAtArcLength(total * i / (n - 1));
        t[0] = t0();
        t[n - 1] = t1();
        return t;
    }

    /** N ≥ 2 world points equally spaced in arc length: #N by 3, flat. */
    public double[] sampleByArcLength(int n) {
        double[] t = arcLengthParameters(n);
        double[] out = new double[3 * n];
        for (int i = 0; i < n; i++) point(t[i], out, 3 * i);
        return out;
    }

    /**
     * The parameter t ∈ [t0, t1] of the point of the curve closest to world point (px, py, pz).
     *
     * <p>In local coordinates (a, b, c) the squared distance is a quartic in t whose derivative is
     * the depressed cubic (2K/L⁴) t³ + (1 − 2(K − m)/L²) t − a = 0, K = w² + h², m = wb + hc. All its
     * real roots inside the range and both range ends are compared, so the answer is the global
     * minimum on the range, not a local one.
     */
    public double closestParameter(double px, double py, double pz) {
        double[] loc = new double[3];
        frame.toLocal(px, py, pz, loc, 0);
        double a = loc[0], b = loc[1], c = loc[2];
        double l2 = halfWidth * halfWidth;
        double kk = w * w + h * h, m = w * b + h * c;
        double p3 = 2 * kk / (l2 * l2), p1 = 1 - 2 * (kk - m) / l2;
        double lo = t0(), hi = t1();
        double best = lo, bestD = localDistance2(lo, a, b, c);
        double dHi = localDistance2(hi, a, b, c);
        if (dHi < bestD) { best = hi; bestD = dHi; }
        for (double r : cubicRoots(p3, p1, -a)) {
            // one Newton polish on g(t) = p3 t³ + p1 t − a
            double g = (p3 * r * r + p1) * r - a, dg = 3 * p3 * r * r + p1;
            if (dg != 0) { double r2 = r - g / dg; if (Double.isFinite(r2)) r = r2; }
            if (r < lo || r > hi) continue;
            double d = localDistance2(r, a, b, c);
            if (d < bestD) { bestD = d; best = r; }
        }
        return best;
    }

    /** Distance from world point (px, py, pz) to the curve (over its range). */
    public double distance(double px, double py, double pz) {
        double t = closestParameter(px, py, pz);
        double[] q = point(t);
        double dx = q[0] - px, dy = q[1] - py, dz = q[2] - pz;
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    private double localDistance2(double t, double a, double b, double c) {
        double p = shape(t);
        double dx = t - a, dy = w * p - b, dz = h * p - c;
        return dx * dx + dy * dy + dz * dz;
    }

    /** Real roots of p3 t³ + p1 t + p0 = 0 (p3 ≥ 0). */
    static double[] cubicRoots(double p3, double p1, double p0) {
        if (p3 == 0 || Math.abs(p3) < 1e-300) {
            return p1 == 0 ? new double[0] : new double[] {-p0 / p1};
        }
        double p = p1 / p3, q = p0 / p3;
        double disc = q * q / 4 + p * p * p / 27;
        if (disc >= 0) {
            double s = Math.sqrt(disc);
            return new double[] {Math.cbrt(-q / 2 + s) + Math.cbrt(-q / 2 - s)};
        }
        double r = 2 * Math.sqrt(-p / 3);
        double phi = Math.acos(Math.max(-1, Math.min(1, 3 * q / (p * r))));
        double[] out = new double[3];
        for (int k = 0; k < 3; k++) out[k] = r * Math.cos((phi - 2 * Math.PI * k) / 3);
        return out;
    }

    /**
     * The exact axis-aligned world bounding box of the range: {minX, minY, minZ, maxX, maxY, maxZ}.
     * Each world coordinate is a quadratic in t, so its extremes lie at the range ends or at its one
     * stationary point.
     */
    public double[] bounds() {
        double[] box = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
                        Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        double[] q = new double[3];
        double[] dir = new double[3], bend = new double[3];
        frame.directionToWorld(1, 0, 0, dir, 0);
        frame.directionToWorld(0, w, h, bend, 0);
        double[] cand = new double[5];
        int n = 0;
        cand[n++] = t0();
        cand[n++] = t1();
        for (int k = 0; k < 3; k++) {
            // coordinate_k(t) = c_k + dir_k t + bend_k (1 − t²/L²): stationary at t = dir_k L² / (2 bend_k)
            if (bend[k] != 0) {
                double ts = dir[k] * halfWidth * halfWidth / (2 * bend[k]);
                if (ts > t0() && ts < t1()) cand[n++] = ts;
            }
        }
        for (int i = 0; i < n; i++) {
            point(cand[i], q, 0);
            for (int k = 0; k < 3; k++) {
                box[k] = Math.min(box[k], q[k]);
                box[k + 3] = Math.max(box[k + 3], q[k]);
            }
        }
        return box;
    }

    @Override
    public String toString() {
        return String.format("ParabolicCurve3D[L=%.6g, w=%.6g, h=%.6g, u∈[%.3f, %.3f]]", halfWidth, w, h, u0, u1);
    }
}
