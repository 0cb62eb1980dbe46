package org.facefit.param.untangle;

/**
 * Limited-memory BFGS (Nocedal 1980; Nocedal &amp; Wright, "Numerical Optimization", Alg. 7.4 two-loop
 * recursion) with a backtracking Armijo line search, for the smooth unconstrained minimisations of
 * {@link FoldoverFreeEnergy}. Curvature pairs with {@code sᵀy ≤ 0} are skipped, so the search
 * direction stays a descent direction. Deterministic.
 *
 * <p>Calling order: construct with the dimension, then {@link #minimize} any number of times (the
 * history is cleared at each call; the work arrays are reused).
 */
public final class Lbfgs {
    /** An objective: returns f(x) and writes ∇f(x) into {@code grad}. */
    public interface Objective { double evaluate(double[] x, double[] grad); }

    /**
     * An approximate inverse Hessian H0 used at the centre of the two-loop recursion (Nocedal &amp;
     * Wright §7.2; a fixed Laplacian as in Liu, Bouaziz, Kavan 2017 "Quasi-Newton methods for real-time
     * simulation of hyperelastic materials"): {@code out = P⁻¹ in}, symmetric positive definite.
     */
    public interface Preconditioner { void apply(double[] in, double[] out); }

    /** Why {@link #minimize} stopped, after how many iterations, with which value. */
    public record Result(int iterations, double value, boolean converged) {}

    /** Armijo sufficient-decrease constant. */
    static final double ARMIJO = 1e-4;
    /** Backtracking factor of the line search. */
    static final double BACKTRACK = 0.5;
    /** Largest number of step halvings per line search. */
    static final int MAX_BACKTRACKS = 60;

    private final int n, m;
    private final double[][] s, y;
    private final double[] rho, alpha;
    private final double[] g, gNew, d, xNew, tmp;
    private Preconditioner pre;
    private int stored, head;

    /** @param n the number of unknowns; @param m the number of curvature pairs kept (5–20). */
    public Lbfgs(int n, int m) {
        this.n = n;
        this.m = m;
        s = new double[m][n];
        y = new double[m][n];
        rho = new double[m];
        alpha = new double[m];
        g = new double[n];
        gNew = new double[n];
        d = new double[n];
        xNew = new double[n];
        tmp = new double[n];
    }

    /** Sets the preconditioner (null: the identity, scaled as usual). */
    public Lbfgs preconditioner(Preconditioner p) {
        this.pre = p;
        return this;
    }

    /**
     * Minimises from {@code x} (updated in place) until the gradient's max norm is below
     * {@code gradTol}, the relative decrease of one step is below {@code relTol}, or
     * {@code maxIterations} steps.
     */
    public Result minimize(Objective f, double[] x, int maxIterations, double gradTol, double relTol) {
        double fx = f.evaluate(x, g);
        stored = 0;
        head = 0;
        int it = 0;
        boolean converged = false;
        for (; it < maxIterations; it++) {
            if (maxAbs(g) < gradTol) { converged = true; break; }
            // two-loop recursion: d = −H g
            System.arraycopy(g, 0, d, 0, n);
            for (int k = 0; k < stored; k++) {
                int j = Math.floorMod(head - 1 - k, m);
                alpha[j] = rho[j] * dot(s[j], d);
                axpy(-alpha[j], y[j], d);
            }
            if (pre != null) {
                // H0 = γ P⁻¹, γ = sᵀy / yᵀP⁻¹y of the newest pair (1 before the first pair)
                double gamma = 1;
                if (stored > 0) {
                    int j = Math.floorMod(head - 1, m);
                    pre.apply(y[j], tmp);
                    gamma = dot(s[j], y[j]) / dot(y[j], tmp);
                }
                pre.apply(d, tmp);
                for (int i = 0; i < n; i++) d[i] = gamma * tmp[i];
            } else {
                double gamma;
                if (stored > 0) {
                    int j = Math.floorMod(head - 1, m);
                    gamma = dot(s[j], y[j]) / dot(y[j], y[j]);
                } else {
                    gamma = 1 / Math.max(1e-300, Math.sqrt(dot(g, g)));
                }
                for (int i = 0; i < n; i++) d[i] *= gamma;
            }
            for (int k = stored - 1; k >= 0; k--) {
                int j = Math.floorMod(head - 1 - k, m);
                double beta = rho[j] * dot(y[j], d);
                axpy(alpha[j] - beta, s[j], d);
            }
            for (int i = 0; i < n; i++) d[i] = -d[i];
            double slope = dot(g, d);
            if (!(slope < 0)) { // not a descent direction: restart with steepest descent
                stored = 0;
                double scale = 1 / Math.max(1e-300, Math.sqrt(dot(g, g)));
                for (int i = 0; i < n; i++) d[i] = -g[i] * scale;
                slope = dot(g, d);
            }
            double step = 1, fNew = Double.NaN;
            boolean accepted = false;
            for (int b = 0; b < MAX_BACKTRACKS; b++) {
                for (int i = 0; i < n; i++) xNew[i] = x[i] + step * d[i];
                fNew = f.evaluate(xNew, gNew);
                if (Double.isFinite(fNew) && fNew <= fx + ARMIJO * step * slope) { accepted = true; break; }
                step *= BACKTRACK;
            }
            if (!accepted) { converged = true; break; }
            int j = head;
            double sy = 0;
            for (int i = 0; i < n; i++) {
                s[j][i] = xNew[i] - x[i];
                y[j][i] = gNew[i] - g[i];
                sy += s[j][i] * y[j][i];
            }
            if (sy > 1e-16 * Math.sqrt(dot(s[j], s[j]) * dot(y[j], y[j]))) {
                rho[j] = 1 / sy;
                head = (head + 1) % m;
                stored = Math.min(stored + 1, m);
            }
            System.arraycopy(xNew, 0, x, 0, n);
            System.arraycopy(gNew, 0, g, 0, n);
            double decrease = fx - fNew;
            fx = fNew;
            if (decrease <= relTol * Math.max(Math.abs(fx), 1e-300)) { it++; converged = true; break; }
        }
        return new Result(it, fx, converged);
    }

    private static double dot(double[] a, double[] b) {
        double r = 0;
        for (int i = 0; i < a.length; i++) r += a[i] * b[i];
        return r;
    }

    private static void axpy(double a, double[] x, double[] y) {
        for (int i = 0; i < x.length; i++) y[i] += a * x[i];
    }

    private static double maxAbs(double[] a) {
        double r = 0;
        for (double v : a) r = Math.max(r, Math.abs(v));
        return r;
    }
}
