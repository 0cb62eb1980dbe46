package org.facefit.craft;

import java.util.Arrays;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;
import org.facefit.facespace.PcaSpace;

/**
 * The upward step of the face hierarchy (the paper's §3.2, Fig. 2, after Zhang et al. 2003): the
 * global face G = s̄ + U c that best explains a face whose working region r has just changed.
 *
 * <p>Zhang et al.'s motion propagation alternates between the nodes of the hierarchy: the changed
 * subregion is projected into its own subspace, the parent is formed from its children and
 * projected into its space, the siblings are updated from the parent, and the points the user moved
 * are held at their positions between the passes, until nothing changes. For FaceFit's two levels
 * that alternation converges to one weighted least-squares fit in the global space, which is solved
 * here directly:
 * <pre>   c = argmin Σ_j ω_j ‖s̄_j + U_j c − y_j‖² + ε Σ_m c_m² / λ_m</pre>
 * with ω_j = κ ({@value #REGION_WEIGHT}) on region r (the node the user changed, held almost fixed)
 * and 1 on every other vertex (the other nodes, which keep as much of their current shape as the
 * global span allows), and a tiny ridge ε = {@value #RIDGE} (mesh units²) for numerical safety. The
 * k×k matrix Uᵀ Ω U + ε Λ⁻¹ depends only on the region: {@link #precompute} factors it (dense
 * Cholesky, EJML), {@link #fit} is two products with U. Calling order: 1. {@link #precompute} once
 * per working region, 2. {@link #fit} per step.
 */
public final class HierarchyFit {
    /** κ: the weight of the working region's vertices. */
    public static final double REGION_WEIGHT = 10;
    /** ε: the ridge on c_m² / λ_m. */
    public static final double RIDGE = 1e-6;

    private final PcaSpace global;
    private double[] omega;
    private LinearSolverDense<DMatrixRMaj> solver;
    private DMatrixRMaj b, c;

    public HierarchyFit(PcaSpace global) {
        this.global = global;
    }

    /**
     * Factors the fit for working region {@code region} (mesh vertex ids; null or empty: every
     * vertex weight 1, a plain projection).
     */
    public void precompute(int[] region) {
        int[] gv = global.vertices();
        int[] slot = new int[Arrays.stream(gv).max().orElse(-1) + 1];
        Arrays.fill(slot, -1);
        for (int i = 0; i < gv.length; i++) slot[gv[i]] = i;
        omega = new double[gv.length];
        Arrays.fill(omega, 1);
        if (region != null) for (int v : region) if (v < slot.length && slot[v] >= 0) omega[slot[v]] = REGION_WEIGHT;
        int k = global.modeCount(), len = 3 * gv.length;
        DMatrixRMaj m = new DMatrixRMaj(k, k);
        double[][] u = new double[k][len];
        for (int a = 0; a < k; a++) for (int j = 0; j < len; j++) u[a][j] = global.mode(a, j);
        for (int a = 0; a < k; a++) {
            for (int bb = a; bb < k; bb++) {
                double s = 0;
                for (int j = 0; j < len; j++) s += omega[j / 3] * u[a][j] * u[bb][j];
                m.set(a, bb, s);
                m.set(bb, a, s);
            }
            m.add(a, a, RIDGE / Math.max(global.variance(a), 1e-300));
        }
        solver = LinearSolverFactory_DDRM.chol(k);
        if (k > 0 && !solver.setA(m)) throw new IllegalStateException("the global fit's normal matrix is not positive definite");
        b = new DMatrixRMaj(k, 1);
        c = new DMatrixRMaj(k, 1);
    }

    /** The coefficients c of the fit to the whole face {@code face} (#V by 3). */
    public double[] coefficients(double[] face) {
        double[] y = global.gather(face);
        int k = global.modeCount();
        if (k == 0) return new double[0];
        for (int a = 0; a < k; a++) {
            double s = 0;
            for (int j = 0; j < y.length; j++) s += omega[j / 3] * global.mode(a, j) * (y[j] - global.mean(j));
            b.set(a, 0, s);
        }
        solver.solve(b, c);
        double[] out = new double[k];
        for (int a = 0; a < k; a++) out[a] = c.get(a, 0);
        return out;
    }

    /** G: a copy of {@code face} whose covered vertices are the global fit s̄ + U c. */
    public double[] fit(double[] face) {
        double[] out = face.clone();
        global.scatter(global.reconstruct(coefficients(face)), out);
        return out;
    }
}
