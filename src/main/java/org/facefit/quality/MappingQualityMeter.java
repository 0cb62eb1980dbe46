package org.facefit.quality;

/**
 * Measures a mapping of triangles from 3D positions to UVs (see {@link MappingQuality}).
 *
 * <p>Stretch (Sander, Snyder, Gortler, Hoppe 2001, "Texture mapping progressive meshes", §3): for the
 * affine map S from a UV triangle to its 3D triangle, with {@code a = S_s·S_s, b = S_s·S_t,
 * c = S_t·S_t}, the singular values are {@code Γ, γ = sqrt(((a+c) ± sqrt((a−c)² + 4b²))/2)};
 * {@code L2 = sqrt((a+c)/2)}, {@code L∞ = Γ}. The surface L2 norm is
 * {@code sqrt(Σ L2(T)² A(T) / Σ A(T))} over 3D areas A; both are multiplied by
 * {@code sqrt(Σ A_uv / Σ A)} so that a scaled isometry scores 1. Degenerate UV triangles are left
 * out of the sums and reported ∞ per triangle; flipped ones are measured with their |area|.
 */
public final class MappingQualityMeter {
    /** A UV triangle is degenerate when |A_uv| is below this fraction of the mean |A_uv|. */
    public static final double DEGENERATE_RELATIVE_AREA = 1e-10;

    private MappingQualityMeter() {}

    /**
     * @param positions      #V by 3
     * @param triangles      #F by 3 vertex ids of the triangles to measure
     * @param uv             #V by 2 per-vertex UVs (in [0,1] texture space)
     * @param featureVertices vertex ids of the feature points (may be empty)
     * @param featureTargets #features by 2 target UVs
     * @param textureWidth   texture size in pixels, to express feature errors in pixels
     */
    public static MappingQuality measure(double[] positions, int[] triangles, double[] uv,
            int[] featureVertices, double[] featureTargets, int textureWidth, int textureHeight) {
        if (featureTargets.length != 2 * featureVertices.length) throw new IllegalArgumentException(featureVertices.length
                + " features but " + featureTargets.length / 2 + " targets");
        double errSum = 0, errMax = 0;
        for (int k = 0; k < featureVertices.length; k++) {
            int v = featureVertices[k];
            double e = Math.hypot((uv[2 * v] - featureTargets[2 * k]) * textureWidth,
                    (uv[2 * v + 1] - featureTargets[2 * k + 1]) * textureHeight);
            errSum += e;
            errMax = Math.max(errMax, e);
        }
        int f = triangles.length / 3;
        double[] area2 = new double[f];
        double meanAbs = 0;
        int positive = 0;
        for (int t = 0; t < f; t++) {
            int i = triangles[3 * t], j = triangles[3 * t + 1], k = triangles[3 * t + 2];
            area2[t] = ((uv[2 * j] - uv[2 * i]) * (uv[2 * k + 1] - uv[2 * i + 1])
                    - (uv[2 * k] - uv[2 * i]) * (uv[2 * j + 1] - uv[2 * i + 1])) / 2;
            meanAbs += Math.abs(area2[t]) / f;
            if (area2[t] > 0) positive++;
        }
        boolean majorityPositive = positive * 2 >= f;
        double[] l2 = new double[f], linf = new double[f], ang = new double[f];
        boolean[] flipped = new boolean[f];
        int flips = 0, degenerate = 0;
        double sumL2sq = 0, sumA3 = 0, sumA2 = 0, maxG = 0, angSum = 0, angMax = 0;
        int measured = 0;
        for (int t = 0; t < f; t++) {
            double a2 = area2[t];
            if (Math.abs(a2) <= DEGENERATE_RELATIVE_AREA * meanAbs || meanAbs == 0) {
                degenerate++;
                l2[t] = linf[t] = ang[t] = Double.POSITIVE_INFINITY;
                continue;
            }
            if ((a2 > 0) != majorityPositive) { flipped[t] = true; flips++; }
            int i = triangles[3 * t], j = triangles[3 * t + 1], k = triangles[3 * t + 2];
            double s1 = uv[2 * i], t1 = uv[2 * i + 1], s2 = uv[2 * j], t2 = uv[2 * j + 1], s3 = uv[2 * k], t3 = uv[2 * k + 1];
            double a = Math.abs(a2);
            double sign = a2 > 0 ? 1 : -1;
            double ss0 = 0, ss1 = 0, ss2 = 0, st0 = 0, st1 = 0, st2 = 0;
            for (int d = 0; d < 3; d++) {
                double q1 = positions[3 * i + d], q2 = positions[3 * j + d], q3 = positions[3 * k + d];
                double ss = (q1 * (t2 - t3) + q2 * (t3 - t1) + q3 * (t1 - t2)) / (2 * a) * sign;
                double st = (q1 * (s3 - s2) + q2 * (s1 - s3) + q3 * (s2 - s1)) / (2 * a) * sign;
                if (d == 0) { ss0 = ss; st0 = st; } else if (d == 1) { ss1 = ss; st1 = st; } else { ss2 = ss; st2 = st; }
            }
            double aa = ss0 * ss0 + ss1 * ss1 + ss2 * ss2;
            double bb = ss0 * st0 + ss1 * st1 + ss2 * st2;
            double cc = st0 * st0 + st1 * st1 + st2 * st2;
            double root = Math.sqrt((aa - cc) * (aa - cc) + 4 * bb * bb);
            double big = Math.sqrt(Math.max(0, (aa + cc + root) / 2));
            double small = Math.sqrt(Math.max(0, (aa + cc - root) / 2));
            l2[t] = Math.sqrt((aa + cc) / 2);
            linf[t] = big;
            ang[t] = small > 0 ? big / small : Double.POSITIVE_INFINITY;
            double a3 = area3(positions, i, j, k);
            sumL2sq += l2[t] * l2[t] * a3;
            sumA3 += a3;
            sumA2 += a;
            angSum += ang[t];
            angMax = Math.max(angMax, ang[t]);
            measured++;
        }
        double norm = sumA3 > 0 ? Math.sqrt(sumA2 / sumA3) : 1;
        for (int t = 0; t < f; t++) {
            if (Double.isFinite(l2[t])) {
                l2[t] *= norm;
                linf[t] *= norm;
                maxG = Math.max(maxG, linf[t]);
            }
        }
        double stretchL2 = sumA3 > 0 ? Math.sqrt(sumL2sq / sumA3) * norm : Double.NaN;
        int nf = featureVertices.length;
        return new MappingQuality(nf == 0 ? 0 : errSum / nf, errMax, flips, degenerate, stretchL2, measured == 0 ? Double.NaN : maxG,
                measured == 0 ? Double.NaN : angSum / measured, measured == 0 ? Double.NaN : angMax, l2, linf, ang, flipped);
    }

    private static double area3(double[] p, int i, int j, int k) {
        double ax = p[3 * j] - p[3 * i], ay = p[3 * j + 1] - p[3 * i + 1], az = p[3 * j + 2] - p[3 * i + 2];
        double bx = p[3 * k] - p[3 * i], by = p[3 * k + 1] - p[3 * i + 1], bz = p[3 * k + 2] - p[3 * i + 2];
        double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
        return Math.sqrt(cx * cx + cy * cy + cz * cz) / 2;
    }
}
