package org.facefit.fit;

import java.util.Arrays;

/**
 * How well moved source points meet the target: nearest-point distances over all source points, and
 * the fraction of them within the inlier threshold used by the last ICP iteration.
 */
public record Residuals(double rms, double median, double max, double inlierFraction, int count) {
    /** The statistics of #P distances (inliers are those ≤ threshold). */
    public static Residuals of(double[] distances, double threshold) {
        if (distances.length == 0) return new Residuals(Double.NaN, Double.NaN, Double.NaN, 0, 0);
        double ss = 0, mx = 0;
        int in = 0;
        for (double d : distances) {
            ss += d * d;
            mx = Math.max(mx, d);
            if (d <= threshold) in++;
        }
        return new Residuals(Math.sqrt(ss / distances.length), median(distances), mx, (double) in / distances.length, distances.length);
    }

    static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
    }
}
