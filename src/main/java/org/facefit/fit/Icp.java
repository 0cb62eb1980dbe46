package org.facefit.fit;

import java.util.Arrays;

/**
 * Iterative closest point, point-to-point (Besl and McKay 1992), each step solved in closed form by
 * {@link Umeyama}: match every moved source point to its nearest target point (k-d tree), reject
 * outliers, re-estimate the transform from the original source points to their matches, repeat until
 * the RMS of the inliers changes by less than {@code tolerance}.
 *
 * <p>Outlier rejection, both applied: a pair is an inlier if its distance is at most
 * {@code outlierFactor} × the median distance (robust against the 10 % or more of scan points that
 * belong to no part of the model, and model parts the scanner never saw), and only the best
 * {@code trimFraction} of pairs are kept (trimmed ICP).
 *
 * <p>Calling order: 1. {@link #Icp(double[], Config)} with the fixed target (builds the tree once)
 * 2. {@link #align(double[], ScaledRigid)} for a source and an initial transform (from landmarks).
 */
public final class Icp {
    /** What ICP may change and how it rejects outliers. */
    public enum Mode { RIGID, SIMILARITY, ANISOTROPIC }

    /**
     * @param mode          RIGID (scale 1), SIMILARITY (one scale) or ANISOTROPIC (one scale per source axis)
     * @param maxIterations iteration cap
     * @param tolerance     stop when the inlier RMS changes by less than this (target units)
     * @param outlierFactor a pair is an outlier beyond this many medians of the distances
     * @param trimFraction  the fraction of best pairs kept (1 = no trimming)
     */
    public record Config(Mode mode, int maxIterations, double tolerance, double outlierFactor, double trimFraction) {
        public static final Config DEFAULT = new Config(Mode.SIMILARITY, 60, 1e-6, 3.0, 0.9);

        public Config {
            if (maxIterations < 1) throw new IllegalArgumentException("maxIterations must be >= 1");
            if (!(trimFraction > 0 && trimFraction <= 1)) throw new IllegalArgumentException("trimFraction must be in (0, 1]");
            if (!(outlierFactor > 0)) throw new IllegalArgumentException("outlierFactor must be > 0");
        }

        public Config withMode(Mode m) {
            return new Config(m, maxIterations, tolerance, outlierFactor, trimFraction);
        }
    }

    /** The outcome: the transform, its residuals, how many iterations ran, whether it converged. */
    public record Result(ScaledRigid transform, Residuals residuals, int iterations, boolean converged) {
    }

    private final double[] target;
    private final KdTree tree;
    private final Config config;

    public Icp(double[] target, Config config) {
        if (target.length < 9) throw new IllegalArgumentException("ICP needs at least 3 target points");
        this.target = target;
        this.tree = new KdTree(target);
        this.config = config;
    }

    /** Aligns {@code source} (#P × 3) to the target starting from {@code initial}. */
    public Result align(double[] source, ScaledRigid initial) {
        int n = source.length / 3;
        ScaledRigid t = initial;
        double[] moved = new double[3];
        double[] d2 = new double[1];
        int[] match = new int[n];
        double[] dist = new double[n];
        double prev = Double.MAX_VALUE;
        double threshold = Double.MAX_VALUE;
        boolean converged = false;
        int it;
        for (it = 1; it <= config.maxIterations(); it++) {
            for (int i = 0; i < n; i++) {
                t.apply(source, 3 * i, moved, 0);
                match[i] = tree.nearest(moved[0], moved[1], moved[2], d2);
                dist[i] = Math.sqrt(d2[0]);
            }
            threshold = threshold(dist);
            int m = 0;
            for (int i = 0; i < n; i++) if (dist[i] <= threshold) m++;
            if (m < 3) break;
            double[] src = new double[3 * m], dst = new double[3 * m];
            double ss = 0;
            int k = 0;
            for (int i = 0; i < n; i++) {
                if (dist[i] > threshold) continue;
                System.arraycopy(source, 3 * i, src, 3 * k, 3);
                System.arraycopy(target, 3 * match[i], dst, 3 * k, 3);
                ss += dist[i] * dist[i];
                k++;
            }
            double rms = Math.sqrt(ss / m);
            Umeyama u = new Umeyama().precompute(src, null);
            t = switch (config.mode()) {
                case SIMILARITY -> u.solve(dst);
                case ANISOTROPIC -> u.solveAnisotropic(dst, 5);
                case RIGID -> {
                    ScaledRigid s = u.solve(dst);
                    yield rigidFrom(src, dst, s);
                }
            };
            if (Math.abs(prev - rms) < config.tolerance()) {
                converged = true;
                break;
            }
            prev = rms;
        }
        // Final residuals with the final transform.
        for (int i = 0; i < n; i++) {
            t.apply(source, 3 * i, moved, 0);
            tree.nearest(moved[0], moved[1], moved[2], d2);
            dist[i] = Math.sqrt(d2[0]);
        }
        return new Result(t, Residuals.of(dist, threshold(dist)), Math.min(it, config.maxIterations()), converged);
    }

    /** Inlier threshold: outlierFactor × median, further cut to the trimFraction quantile. */
    private double threshold(double[] dist) {
        double[] s = dist.clone();
        Arrays.sort(s);
        double med = s[s.length / 2];
        double byMedian = config.outlierFactor() * Math.max(med, 1e-12);
        int keep = Math.max(3, (int) Math.ceil(config.trimFraction() * s.length)) - 1;
        double byTrim = s[Math.min(keep, s.length - 1)];
        return Math.min(byMedian, byTrim);
    }

    /** The rigid part of a similarity fit: same rotation, scale 1, translation re-centred. */
    private static ScaledRigid rigidFrom(double[] src, double[] dst, ScaledRigid s) {
        int n = src.length / 3;
        double[] ms = new double[3], md = new double[3];
        for (int i = 0; i < n; i++) for (int a = 0; a < 3; a++) {
            ms[a] += src[3 * i + a] / n;
            md[a] += dst[3 * i + a] / n;
        }
        double[] r = s.rotation();
        double[] t = new double[3];
        for (int a = 0; a < 3; a++) t[a] = md[a] - (r[3 * a] * ms[0] + r[3 * a + 1] * ms[1] + r[3 * a + 2] * ms[2]);
        return new ScaledRigid(r, new double[] {1, 1, 1}, t);
    }
}
