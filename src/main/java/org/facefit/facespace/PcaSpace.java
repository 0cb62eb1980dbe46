package org.facefit.facespace;

import java.util.Arrays;
import java.util.Locale;
import java.util.SplittableRandom;

/**
 * A linear (PCA) shape space over a set of vertices: S = s̄ + Σ_i c_i·u_i with orthonormal modes u_i
 * and mode variances λ_i, after Blanz and Vetter's morphable model (the paper's §2 and its
 * reference [1]). One such space covers the whole face (the global node of the paper's Fig. 2),
 * one each region (the bottom nodes). Vectors are the subset's coordinates x0 y0 z0 x1 …; methods
 * that take or return a whole face use the mesh's flat #V by 3 positions.
 */
public final class PcaSpace {
    private final int[] vertices;
    private final double[] mean;
    private final double[][] modes;
    private final double[] variances;
    private final double totalVariance;
    private final int sampleCount;

    /**
     * @param vertices      the mesh vertices the space covers, in coordinate order
     * @param mean          3·|vertices| mean coordinates
     * @param modes         k orthonormal modes of 3·|vertices| coordinates, by decreasing variance
     * @param variances     k mode variances λ_i
     * @param totalVariance the variance of the data over all modes (kept or not)
     * @param sampleCount   how many faces the space was built from
     */
    public PcaSpace(int[] vertices, double[] mean, double[][] modes, double[] variances, double totalVariance, int sampleCount) {
        if (mean.length != 3 * vertices.length) throw new IllegalArgumentException("mean must have 3 coordinates per vertex");
        if (modes.length != variances.length) throw new IllegalArgumentException("one variance per mode");
        for (double[] m : modes) if (m.length != mean.length) throw new IllegalArgumentException("modes must match the mean's length");
        this.vertices = vertices.clone();
        this.mean = mean.clone();
        this.modes = modes;
        this.variances = variances.clone();
        this.totalVariance = totalVariance;
        this.sampleCount = sampleCount;
    }

    /** The covered vertices (a copy). */
    public int[] vertices() { return vertices.clone(); }

    public int vertexCount() { return vertices.length; }

    /** Number of kept modes k. */
    public int modeCount() { return modes.length; }

    /** Mode variance λ_i. */
    public double variance(int i) { return variances[i]; }

    /** The variance over all modes, kept or not. */
    public double totalVariance() { return totalVariance; }

    /** Share of the total variance that modes 0..k−1 explain. */
    public double explained(int k) {
        double s = 0;
        for (int i = 0; i < k; i++) s += variances[i];
        return totalVariance > 0 ? s / totalVariance : 1;
    }

    public int sampleCount() { return sampleCount; }

    /** Mean coordinate j. */
    public double mean(int j) { return mean[j]; }

    /** Coordinate j of mode i. */
    public double mode(int i, int j) { return modes[i][j]; }

    /** The subset's coordinates of a whole face. */
    public double[] gather(double[] positions) {
        double[] s = new double[mean.length];
        for (int i = 0; i < vertices.length; i++) {
            System.arraycopy(positions, 3 * vertices[i], s, 3 * i, 3);
        }
        return s;
    }

    /** Coefficients c_i = u_i · (s − s̄) of a face (whole-face positions). */
    public double[] project(double[] positions) {
        double[] s = gather(positions);
        for (int j = 0; j < s.length; j++) s[j] -= mean[j];
        double[] c = new double[modes.length];
        int i = 0;
        // four modes per pass: four independent sums share each load of s (the JIT does not reorder one sum)
        for (; i + 4 <= modes.length; i += 4) {
            double[] u0 = modes[i], u1 = modes[i + 1], u2 = modes[i + 2], u3 = modes[i + 3];
            double d0 = 0, d1 = 0, d2 = 0, d3 = 0;
            for (int j = 0; j < s.length; j++) {
                double x = s[j];
                d0 += u0[j] * x;
                d1 += u1[j] * x;
                d2 += u2[j] * x;
                d3 += u3[j] * x;
            }
            c[i] = d0;
            c[i + 1] = d1;
            c[i + 2] = d2;
            c[i + 3] = d3;
        }
        for (; i < modes.length; i++) c[i] = dot(modes[i], s);
        return c;
    }

    private static double dot(double[] u, double[] s) {
        double d = 0;
        for (int j = 0; j < s.length; j++) d += u[j] * s[j];
        return d;
    }

    /** The subset's coordinates s̄ + Σ c_i·u_i (fewer coefficients than modes use the first ones). */
    public double[] reconstruct(double[] coefficients) {
        if (coefficients.length > modes.length) throw new IllegalArgumentException(coefficients.length + " coefficients for "
                + modes.length + " modes");
        double[] s = mean.clone();
        for (int i = 0; i < coefficients.length; i++) {
            double c = coefficients[i];
            if (c == 0) continue;
            double[] u = modes[i];
            for (int j = 0; j < s.length; j++) s[j] += c * u[j];
        }
        return s;
    }

    /**
     * A copy of a whole face whose covered vertices are replaced by their projection into this space
     * (exact: a population member with every mode kept comes back to round-off).
     */
    public double[] projectFace(double[] positions) {
        double[] out = positions.clone();
        scatter(reconstruct(project(positions)), out);
        return out;
    }

    /**
     * A copy of a whole face whose covered vertices move towards their projection by their weights:
     * the blended form of {@link #projectFace(double[])} (see {@link #blend}).
     */
    public double[] projectFace(double[] positions, double[] weights) {
        double[] out = positions.clone();
        blend(reconstruct(project(positions)), weights, out);
        return out;
    }

    /** Writes subset coordinates into whole-face positions (exact: every covered vertex takes its new value). */
    public void scatter(double[] subset, double[] positions) {
        for (int i = 0; i < vertices.length; i++) System.arraycopy(subset, 3 * i, positions, 3 * vertices[i], 3);
    }

    /**
     * Writes subset coordinates into whole-face positions, blended: covered vertex i moves from its
     * current position p_i by w_i·(s_i − p_i), so the face keeps p_i where w_i = 0 and takes s_i where
     * w_i = 1. With {@link RegionWeights} (0 on the region's border ring, rising smoothly to 1 inside)
     * a regional result fades into its surroundings: the paper's §3.2 edits one region of Fig. 2's
     * hierarchy without tearing the surface at the region's border. Vertices outside the space are
     * never touched.
     *
     * @param weights one weight per covered vertex, in the order of {@link #vertices()}
     */
    public void blend(double[] subset, double[] weights, double[] positions) {
        if (weights.length != vertices.length) throw new IllegalArgumentException(weights.length + " weights for "
                + vertices.length + " vertices");
        for (int i = 0; i < vertices.length; i++) {
            double w = weights[i];
            int o = 3 * vertices[i];
            for (int c = 0; c < 3; c++) positions[o + c] += w * (subset[3 * i + c] - positions[o + c]);
        }
    }

    /** RMS and largest vertex distance between a face's covered vertices and their projection, in mesh units. */
    public double[] reconstructionError(double[] positions) {
        double[] s = gather(positions), r = reconstruct(project(positions));
        double sum = 0, max = 0;
        for (int i = 0; i < vertices.length; i++) {
            double dx = s[3 * i] - r[3 * i], dy = s[3 * i + 1] - r[3 * i + 1], dz = s[3 * i + 2] - r[3 * i + 2];
            double d2 = dx * dx + dy * dy + dz * dz;
            sum += d2;
            max = Math.max(max, d2);
        }
        return new double[] {Math.sqrt(sum / Math.max(1, vertices.length)), Math.sqrt(max)};
    }

    /** Random coefficients c_i ~ N(0, λ_i), each clamped to ±limit·√λ_i. */
    public double[] sampleCoefficients(SplittableRandom rng, double limit) {
        double[] c = new double[modes.length];
        for (int i = 0; i < c.length; i++) {
            double u = 1 - rng.nextDouble(), v = rng.nextDouble();
            double g = Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
            c[i] = Math.max(-limit, Math.min(limit, g)) * Math.sqrt(variances[i]);
        }
        return c;
    }

    @Override
    public String toString() {
        return "PcaSpace[" + vertices.length + " vertices, " + modes.length + " modes, explained "
                + String.format(Locale.ROOT, "%.4f", explained(modes.length)) + ", variances "
                        + Arrays.toString(Arrays.copyOf(variances, Math.min(3, variances.length))) + "…]";
    }
}
