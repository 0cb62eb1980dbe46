package org.facefit.facespace;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.FaceMeasurer;

/**
 * The mean weights of the population's region modifiers, fitted so that the average face meets the
 * anthropometric norms (the paper's §2 builds its face space from real faces, which meet them by
 * construction; the MakeHuman head does not: its intercanthal width lies 3 SD above the norm). One
 * unknown per feature (a midline modifier, or a left/right pair sharing one weight, as
 * {@link PopulationSampler} draws them). With r_j(x) = (m_j(x) − t_j) / s_j the z-score of
 * measurement j of the face base + the sampler's expected macro mix, head shapes and face units +
 * Σ_k modifier_k(x_k) against the target t_j (the mean
 * of the women's and men's norms, s_j the mean of their SDs), the fit minimises
 * Σ_j r_j² + μ Σ_k x_k², |x_k| ≤ {@link #MAX_WEIGHT}, by {@link #ITERATIONS} Gauss–Newton steps with
 * the Jacobian from central differences (step {@link #STEP}); each step factors the normal
 * equations once (EJML Cholesky, precompute then solve).
 */
public final class NormFit {
    /** Ridge weight μ: a modifier at full weight costs as much as a measurement 0.55 SD off. */
    public static final double RIDGE = 0.3;
    /** The largest mean weight, so that the spread round it has room inside [−1, 1]. */
    public static final double MAX_WEIGHT = 0.6;
    public static final int ITERATIONS = 4;
    /** Central-difference step in modifier weight. */
    public static final double STEP = 0.1;

    private NormFit() {
    }

    /**
     * @param library  the targets
     * @param base     the reference head's flat positions
     * @param reference the landmarks
     * @param women    the women's norms (a set with SDs)
     * @param men      the men's norms, same measurements in the same order
     * @param mmPerUnit millimetres per mesh unit
     * @return feature key → mean weight ({@link PopulationSampler#featureKey}), in library order
     */
    public static Map<String, Double> fit(TargetLibrary library, double[] base, ReferenceModel reference, ConstraintSet women,
            ConstraintSet men, double mmPerUnit) {
        int nm = women.measurements().size();
        if (men.measurements().size() != nm) throw new IllegalArgumentException("the two norm sets differ in length");
        double[] target = new double[nm], scale = new double[nm];
        for (int j = 0; j < nm; j++) {
            target[j] = (women.measurements().get(j).mean() + men.measurements().get(j).mean()) / 2;
            scale[j] = (women.measurements().get(j).sd() + men.measurements().get(j).sd()) / 2;
        }
        Map<String, List<Modifier>> features = new LinkedHashMap<>();
        for (Modifier m : library.modifiers()) {
            if (m.isPair()) features.computeIfAbsent(PopulationSampler.featureKey(m), k -> new ArrayList<>()).add(m);
        }
        List<List<Modifier>> vars = new ArrayList<>(features.values());
        int n = vars.size();
        double[] start = base.clone();
        int ne = TargetLibrary.ETHNICITIES.size();
        for (int e = 0; e < ne; e++) {
            library.femaleMacros().get(e).addTo(start, 0.5 / ne);
            library.maleMacros().get(e).addTo(start, 0.5 / ne);
        }
        // the sampler's other parts at their expected weights: head shapes p·h/2, face units ½·σ_u·√(2/π)
        PopulationSampler.Config c = PopulationSampler.Config.defaults();
        for (Modifier m : library.modifiers()) if (!m.isPair()) m.apply(start, c.shapeChance() * c.shapeMax() / 2);
        for (MorphTarget u : library.faceUnits()) u.addTo(start, 0.5 * c.unitSigma() * Math.sqrt(2 / Math.PI));
        FaceMeasurer measurer = new FaceMeasurer(women, mmPerUnit);
        double[] x = new double[n];
        LinearSolverDense<DMatrixRMaj> solver = LinearSolverFactory_DDRM.symmPosDef(n);
        for (int it = 0; it < ITERATIONS; it++) {
            double[] r = residuals(face(start, vars, x), measurer, reference, target, scale);
            DMatrixRMaj a = new DMatrixRMaj(nm, n);
            for (int k = 0; k < n; k++) {
                double[] up = x.clone(), down = x.clone();
                up[k] += STEP;
                down[k] -= STEP;
                double[] ru = residuals(face(start, vars, up), measurer, reference, target, scale);
                double[] rd = residuals(face(start, vars, down), measurer, reference, target, scale);
                for (int j = 0; j < nm; j++) a.set(j, k, (ru[j] - rd[j]) / (2 * STEP));
            }
            // (AᵀA + μI) x' = Aᵀ(A x − r)
            DMatrixRMaj normal = new DMatrixRMaj(n, n), rhs = new DMatrixRMaj(n, 1);
            for (int p = 0; p < n; p++) {
                for (int q = p; q < n; q++) {
                    double s = 0;
                    for (int j = 0; j < nm; j++) s += a.get(j, p) * a.get(j, q);
                    normal.set(p, q, s + (p == q ? RIDGE : 0));
                    normal.set(q, p, s + (p == q ? RIDGE : 0));
                }
            }
            for (int j = 0; j < nm; j++) {
                double ax = 0;
                for (int k = 0; k < n; k++) ax += a.get(j, k) * x[k];
                double b = ax - r[j];
                for (int k = 0; k < n; k++) rhs.add(k, 0, a.get(j, k) * b);
            }
            if (!solver.setA(normal)) throw new IllegalStateException("the normal equations are not positive definite");
            DMatrixRMaj sol = new DMatrixRMaj(n, 1);
            solver.solve(rhs, sol);
            for (int k = 0; k < n; k++) x[k] = Math.max(-MAX_WEIGHT, Math.min(MAX_WEIGHT, sol.get(k)));
        }
        Map<String, Double> out = new LinkedHashMap<>();
        int k = 0;
        for (String key : features.keySet()) out.put(key, x[k++]);
        return out;
    }

    private static double[] face(double[] start, List<List<Modifier>> vars, double[] x) {
        double[] p = start.clone();
        for (int k = 0; k < x.length; k++) for (Modifier m : vars.get(k)) m.apply(p, x[k]);
        return p;
    }

    private static double[] residuals(double[] p, FaceMeasurer m, ReferenceModel ref, double[] target, double[] scale) {
        AnthropometryReport rep = m.measure(p, ref.landmarks());
        double[] r = new double[target.length];
        for (int j = 0; j < r.length; j++) r[j] = (rep.measurements().get(j).value() - target[j]) / scale[j];
        return r;
    }
}
