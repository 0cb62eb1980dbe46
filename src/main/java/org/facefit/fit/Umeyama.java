package org.facefit.fit;

import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.CommonOps_DDRM;
import org.ejml.dense.row.SingularOps_DDRM;
import org.ejml.dense.row.factory.DecompositionFactory_DDRM;
import org.ejml.interfaces.decomposition.SingularValueDecomposition_F64;

/**
 * The least-squares similarity between two point sets in closed form (Umeyama 1991, "Least-squares
 * estimation of transformation parameters between two point patterns", IEEE PAMI 13(4), Eqs. 34–42):
 * with μ the means, σ²ₓ the source variance and Σ = (1/n) Σᵢ (yᵢ − μ_y)(xᵢ − μ_x)ᵀ = U D Vᵀ,
 * <pre>  S = diag(1, 1, det U · det V),   R = U S Vᵀ,   c = tr(D S) / σ²ₓ,   t = μ_y − c R μ_x.</pre>
 * S keeps R a rotation even when the best orthogonal matrix would be a reflection.
 *
 * <p>Calling order: {@link #precompute(double[], double[])} with the source points and optional
 * weights (centres them once), then {@link #solve(double[])} for one or more target sets. The
 * one-call {@link #estimate(double[], double[])} does both. {@link #solveAnisotropic} alternates
 * Procrustes rotations with per-axis scales for a scale along each source axis.
 */
public final class Umeyama {
    private double[] src;
    private double[] w;
    private double wsum;
    private final double[] mx = new double[3];
    private double varX;
    private final double[] axisVar = new double[3];

    /** Least-squares similarity mapping {@code src} (#P × 3) onto {@code dst} (#P × 3). */
    public static ScaledRigid estimate(double[] src, double[] dst) {
        return new Umeyama().precompute(src, null).solve(dst);
    }

    /**
     * @param src     #P × 3 source points (P ≥ 3, not all collinear)
     * @param weights #P non-negative weights, or null for all 1
     */
    public Umeyama precompute(double[] src, double[] weights) {
        if (src.length < 9 || src.length % 3 != 0) throw new IllegalArgumentException("need at least 3 points, #P x 3 flat");
        this.src = src;
        this.w = weights;
        int n = src.length / 3;
        wsum = 0;
        mx[0] = mx[1] = mx[2] = 0;
        for (int i = 0; i < n; i++) {
            double wi = weight(i);
            wsum += wi;
            for (int a = 0; a < 3; a++) mx[a] += wi * src[3 * i + a];
        }
        if (!(wsum > 0)) throw new IllegalArgumentException("weights sum to zero");
        for (int a = 0; a < 3; a++) mx[a] /= wsum;
        varX = 0;
        axisVar[0] = axisVar[1] = axisVar[2] = 0;
        for (int i = 0; i < n; i++) {
            double wi = weight(i);
            for (int a = 0; a < 3; a++) {
                double d = src[3 * i + a] - mx[a];
                axisVar[a] += wi * d * d;
                varX += wi * d * d;
            }
        }
        varX /= wsum;
        for (int a = 0; a < 3; a++) axisVar[a] /= wsum;
        return this;
    }

    private double weight(int i) {
        return w == null ? 1 : w[i];
    }

    /** The similarity (equal scales) mapping the precomputed source onto {@code dst}. */
    public ScaledRigid solve(double[] dst) {
        double[] my = mean(dst);
        double[] cov = covariance(dst, my, new double[] {1, 1, 1});
        double[] rotation = new double[9];
        double traceDS = procrustes(cov, rotation);
        double c = traceDS / varX;
        return ScaledRigid.similarity(rotation, c, translation(rotation, new double[] {c, c, c}, my));
    }

    /**
     * Rotation and per-axis scale (along the source axes) mapping the source onto {@code dst}, by
     * alternating: R from Procrustes on diag(s)·x, then each sₐ in closed form for fixed R
     * (sₐ = Σ xₐ (Rᵀ y)ₐ / Σ xₐ², centred). Starts from the similarity solution.
     */
    public ScaledRigid solveAnisotropic(double[] dst, int iterations) {
        ScaledRigid sim = solve(dst);
        double[] my = mean(dst);
        double[] s = sim.scale();
        double[] rotation = sim.rotation();
        int n = src.length / 3;
        for (int it = 0; it < iterations; it++) {
            procrustes(covariance(dst, my, s), rotation);
            double[] num = new double[3];
            for (int i = 0; i < n; i++) {
                double wi = weight(i);
                double y0 = dst[3 * i] - my[0], y1 = dst[3 * i + 1] - my[1], y2 = dst[3 * i + 2] - my[2];
                for (int a = 0; a < 3; a++) {
                    // (Rᵀ y)ₐ = column a of R dotted with y
                    double ry = rotation[a] * y0 + rotation[3 + a] * y1 + rotation[6 + a] * y2;
                    num[a] += wi * (src[3 * i + a] - mx[a]) * ry;
                }
            }
            for (int a = 0; a < 3; a++) s[a] = axisVar[a] > 0 ? num[a] / wsum / axisVar[a] : s[a];
        }
        return new ScaledRigid(rotation, s, translation(rotation, s, my));
    }

    private double[] mean(double[] dst) {
        if (dst.length != src.length) throw new IllegalArgumentException("source has " + src.length / 3
                + " points, target " + dst.length / 3);
        double[] my = new double[3];
        for (int i = 0; i < dst.length / 3; i++) for (int a = 0; a < 3; a++) my[a] += weight(i) * dst[3 * i + a];
        for (int a = 0; a < 3; a++) my[a] /= wsum;
        return my;
    }

    /** Σ = (1/W) Σᵢ wᵢ (yᵢ − μ_y)(diag(s)(xᵢ − μ_x))ᵀ, row-major 3 × 3. */
    private double[] covariance(double[] dst, double[] my, double[] s) {
        double[] cov = new double[9];
        for (int i = 0; i < dst.length / 3; i++) {
            double wi = weight(i);
            for (int r = 0; r < 3; r++) {
                double y = dst[3 * i + r] - my[r];
                for (int c = 0; c < 3; c++) cov[3 * r + c] += wi * y * s[c] * (src[3 * i + c] - mx[c]);
            }
        }
        for (int k = 0; k < 9; k++) cov[k] /= wsum;
        return cov;
    }

    /** R = U S Vᵀ from the SVD of {@code cov} (reflection-safe); returns tr(D S). */
    private static double procrustes(double[] cov, double[] rotationOut) {
        DMatrixRMaj a = new DMatrixRMaj(3, 3, true, cov);
        SingularValueDecomposition_F64<DMatrixRMaj> svd = DecompositionFactory_DDRM.svd(3, 3, true, true, false);
        if (!svd.decompose(a)) throw new IllegalStateException("SVD of the 3x3 covariance failed");
        DMatrixRMaj u = svd.getU(null, false), wm = svd.getW(null), v = svd.getV(null, false);
        SingularOps_DDRM.descendingOrder(u, false, wm, v, false);
        double d = CommonOps_DDRM.det(u) * CommonOps_DDRM.det(v) < 0 ? -1 : 1;
        DMatrixRMaj sv = new DMatrixRMaj(3, 3);
        DMatrixRMaj vt = new DMatrixRMaj(3, 3);
        CommonOps_DDRM.transpose(v, vt);
        DMatrixRMaj us = u.copy();
        for (int r = 0; r < 3; r++) us.set(r, 2, us.get(r, 2) * d);
        CommonOps_DDRM.mult(us, vt, sv);
        System.arraycopy(sv.data, 0, rotationOut, 0, 9);
        return wm.get(0, 0) + wm.get(1, 1) + d * wm.get(2, 2);
    }

    private double[] translation(double[] rotation, double[] s, double[] my) {
        double[] t = new double[3];
        for (int r = 0; r < 3; r++) {
            t[r] = my[r];
            for (int c = 0; c < 3; c++) t[r] -= rotation[3 * r + c] * s[c] * mx[c];
        }
        return t;
    }
}
