package org.facefit.param.untangle;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.data.DMatrixSparseTriplet;
import org.ejml.ops.DConvertMatrixStruct;
import org.facefit.linalg.MinimumDegree;
import org.facefit.linalg.SparseSolver;

/**
 * The regularised untangling energy of Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov,
 * "Foldover-free maps in 50 lines of code" (ACM TOG 40(4), 2021; its energy with the regularised denominator χ) over a set of triangles
 * whose vertices are partly free (the unknowns) and partly fixed:
 * <pre>
 *   E_ε(U) = Σ_t w_t [ (1−θ)·tr(JᵀJ)/χ(det J, ε) + θ·(det²J + 1)/χ(det J, ε) ],
 *   χ(D, ε) = (D + sqrt(ε² + D²)) / 2,    w_t = A_t / Σ A,
 * </pre>
 * J the Jacobian of the UV triangle with respect to its reference shape: the 3D triangle in its own
 * 2D frame, scaled so that the total reference area equals the total (signed) UV area of the
 * triangles, so that an isometry up to the global scale has det J = 1. For every ε &gt; 0 the energy
 * is smooth on all of R^2n (χ &gt; 0); as ε → 0 it becomes the (infinite outside the fold-free set)
 * Winslow / symmetric-Dirichlet-like barrier {@code tr/det}, {@code (det²+1)/det}.
 *
 * <p>Orientation: the reference frame is mirrored when the map's majority orientation is clockwise,
 * so "det J &gt; 0" means "not flipped" in either case.
 */
public final class FoldoverFreeEnergy implements Lbfgs.Objective {
    /** Weight θ of the area term (the paper's choice, 1/128). */
    public static final double THETA = 1.0 / 128;

    /** Diagonal shift of {@link #stiffnessPreconditioner}, relative to the mean diagonal. */
    static final double STIFFNESS_SHIFT = 1e-6;

    final int[] tris;
    final int[] var;          // vertex → unknown index (2 doubles each), −1 fixed
    private final double[] fixedUv;   // #V by 2, read for fixed vertices
    final double[] gx, gy;    // per corner, reference gradient of the barycentric basis
    final double[] w;         // per triangle weight
    private double eps = 1;
    private int evaluations;

    /**
     * @param positions #V by 3 (the 3D mesh)
     * @param triangles the triangles of the energy, #F by 3 vertex ids
     * @param var       per mesh vertex the index k of its unknown pair x[2k], x[2k+1]; −1 = fixed
     * @param uv        #V by 2: the fixed vertices' UVs (kept by reference, read at every evaluation)
     * @param orientation +1 when the map is counter-clockwise (majority), −1 when clockwise
     */
    public FoldoverFreeEnergy(double[] positions, int[] triangles, int[] var, double[] uv, int orientation) {
        this.tris = triangles;
        this.var = var;
        this.fixedUv = uv;
        int f = triangles.length / 3;
        gx = new double[3 * f];
        gy = new double[3 * f];
        w = new double[f];
        double area3 = 0, areaUv = 0;
        double[] qx = new double[3], qy = new double[3];
        for (int t = 0; t < f; t++) {
            int i = triangles[3 * t], j = triangles[3 * t + 1], k = triangles[3 * t + 2];
            double e1x = positions[3 * j] - positions[3 * i], e1y = positions[3 * j + 1] - positions[3 * i + 1], e1z = positions[3 * j + 2]
                    - positions[3 * i + 2];
            double e2x = positions[3 * k] - positions[3 * i], e2y = positions[3 * k + 1] - positions[3 * i + 1], e2z = positions[3 * k + 2]
                    - positions[3 * i + 2];
            double l1 = Math.sqrt(e1x * e1x + e1y * e1y + e1z * e1z);
            double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
            double twiceArea = Math.sqrt(nx * nx + ny * ny + nz * nz);
            qx[0] = 0; qy[0] = 0;
            qx[1] = l1; qy[1] = 0;
            qx[2] = l1 > 0 ? (e1x * e2x + e1y * e2y + e1z * e2z) / l1 : 0;
            qy[2] = l1 > 0 ? orientation * twiceArea / l1 : 0;
            double a2 = orientation * twiceArea; // signed 2·area of the reference triangle
            for (int c = 0; c < 3; c++) {
                int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
                gx[3 * t + c] = a2 != 0 ? -(qy[c2] - qy[c1]) / a2 : 0;
                gy[3 * t + c] = a2 != 0 ? (qx[c2] - qx[c1]) / a2 : 0;
            }
            w[t] = twiceArea / 2;
            area3 += twiceArea / 2;
            areaUv += orientation * ((uv[2 * j] - uv[2 * i]) * (uv[2 * k + 1] - uv[2 * i + 1])
                    - (uv[2 * k] - uv[2 * i]) * (uv[2 * j + 1] - uv[2 * i + 1])) / 2;
        }
        // scale the reference by s (areas by s²) so Σ s²A = Σ A_uv: gradients scale by 1/s
        double s = areaUv > 0 && area3 > 0 ? Math.sqrt(areaUv / area3) : 1;
        for (int c = 0; c < gx.length; c++) { gx[c] /= s; gy[c] /= s; }
        for (int t = 0; t < f; t++) w[t] = area3 > 0 ? w[t] / area3 : 1.0 / f;
    }

    /** How many times {@link #evaluate} ran. */
    public int evaluations() { return evaluations; }

    /** Sets the regularisation ε (&gt; 0). */
    public void epsilon(double e) { this.eps = e; }

    public double epsilon() { return eps; }

    /** χ(D, ε) = (D + sqrt(ε² + D²)) / 2 (the paper's regularisation): positive, → max(D, 0) as ε → 0. */
    public static double chi(double d, double e) { return (d + Math.sqrt(e * e + d * d)) / 2; }

    private double u(double[] x, int v, int d) {
        int k = var[v];
        return k >= 0 ? x[2 * k + d] : fixedUv[2 * v + d];
    }

    /** The smallest det J over the triangles at the unknowns {@code x}. */
    public double minDet(double[] x) {
        double m = Double.POSITIVE_INFINITY;
        int f = w.length;
        double[] j = new double[4];
        for (int t = 0; t < f; t++) m = Math.min(m, det(x, t, j));
        return m;
    }

    /** Triangles with det J ≤ 0 at {@code x}. */
    public int invertedCount(double[] x) {
        int n = 0;
        double[] j = new double[4];
        for (int t = 0; t < w.length; t++) if (det(x, t, j) <= 0) n++;
        return n;
    }

    private double det(double[] x, int t, double[] j) {
        jacobian(x, t, j);
        return j[0] * j[3] - j[1] * j[2];
    }

    /**
     * The Jacobian J = [[a, b], [c, d]] of triangle t at the unknowns {@code x}, row-major into
     * {@code j}: (a, b) the reference gradient of u, (c, d) that of v.
     */
    void jacobian(double[] x, int t, double[] j) {
        double a = 0, b = 0, c = 0, d = 0;
        for (int q = 0; q < 3; q++) {
            int v = tris[3 * t + q];
            double uu = u(x, v, 0), vv = u(x, v, 1);
            a += uu * gx[3 * t + q];
            b += uu * gy[3 * t + q];
            c += vv * gx[3 * t + q];
            d += vv * gy[3 * t + q];
        }
        j[0] = a;
        j[1] = b;
        j[2] = c;
        j[3] = d;
    }

    /** E_ε and its gradient, summed in triangle order (deterministic). */
    @Override
    public double evaluate(double[] x, double[] grad) {
        evaluations++;
        Arrays.fill(grad, 0);
        double eps2 = eps * eps, e = 0;
        double[] j = new double[4];
        for (int t = 0; t < w.length; t++) {
            jacobian(x, t, j);
            double a = j[0], b = j[1], c = j[2], d = j[3];
            double det = a * d - b * c;
            double root = Math.sqrt(eps2 + det * det);
            double chi = (det + root) / 2;
            double dchi = chi / root; // dχ/dD
            double tr = a * a + b * b + c * c + d * d;
            double num = (1 - THETA) * tr + THETA * (det * det + 1);
            e += w[t] * num / chi;
            // dE/dJ = w [ ((1−θ)·2J + θ·2D·dD/dJ)/χ − num/χ²·χ'·dD/dJ ],  dD/dJ = [[d, −c], [−b, a]]
            double kD = w[t] * (THETA * 2 * det / chi - num / (chi * chi) * dchi);
            double kJ = w[t] * (1 - THETA) * 2 / chi;
            double ga = kJ * a + kD * d, gb = kJ * b - kD * c, gc = kJ * c - kD * b, gd = kJ * d + kD * a;
            for (int q = 0; q < 3; q++) {
                int k = var[tris[3 * t + q]];
                if (k < 0) continue;
                grad[2 * k] += ga * gx[3 * t + q] + gb * gy[3 * t + q];
                grad[2 * k + 1] += gc * gx[3 * t + q] + gd * gy[3 * t + q];
            }
        }
        return e;
    }

    /**
     * A preconditioner for {@link Lbfgs}: the Dirichlet (cotangent) stiffness of the reference
     * triangles on the free vertices, {@code K_kl = 2(1−θ) Σ_t w_t ∇φ_k·∇φ_l} — the Hessian of the
     * energy's trace term at the identity, up to the barrier's scaling — the same matrix for u and v,
     * factored once (Cholesky, minimum degree order). SPD when every connected part of the free
     * vertices touches a fixed vertex.
     *
     * @param unknowns the number of free vertices (x has 2·unknowns entries)
     */
    public Lbfgs.Preconditioner stiffnessPreconditioner(int unknowns) {
        HashMap<Long, Double> entries = new HashMap<>();
        double[] diag = new double[unknowns];
        for (int t = 0; t < w.length; t++) {
            for (int a = 0; a < 3; a++) {
                int ka = var[tris[3 * t + a]];
                if (ka < 0) continue;
                for (int b = 0; b < 3; b++) {
                    int kb = var[tris[3 * t + b]];
                    if (kb < 0) continue;
                    double val = 2 * (1 - THETA) * w[t] * (gx[3 * t + a] * gx[3 * t + b] + gy[3 * t + a] * gy[3 * t + b]);
                    if (ka == kb) diag[ka] += val;
                    else entries.merge((long) ka * unknowns + kb, val, Double::sum);
                }
            }
        }
        double mean = 0;
        for (double d : diag) mean += d / unknowns;
        DMatrixSparseTriplet k = new DMatrixSparseTriplet(unknowns, unknowns, entries.size() + unknowns);
        // a tiny shift keeps K definite where reference triangles are degenerate
        for (int i = 0; i < unknowns; i++) k.addItem(i, i, diag[i] + STIFFNESS_SHIFT * mean);
        for (Map.Entry<Long, Double> e : entries.entrySet()) k.addItem((int) (e.getKey() / unknowns),
                (int) (e.getKey() % unknowns), e.getValue());
        DMatrixSparseCSC csc = DConvertMatrixStruct.convert(k, (DMatrixSparseCSC) null);
        SparseSolver solver = new SparseSolver();
        solver.precompute(csc, new MinimumDegree(), SparseSolver.Kind.SPD);
        double[][] b = new double[2][unknowns], xs = new double[2][unknowns];
        return (in, out) -> {
            for (int i = 0; i < unknowns; i++) { b[0][i] = in[2 * i]; b[1][i] = in[2 * i + 1]; }
            solver.solve(b, xs); // u and v in one pass over the factor
            for (int i = 0; i < unknowns; i++) { out[2 * i] = xs[0][i]; out[2 * i + 1] = xs[1][i]; }
        };
    }

    /** The energy at {@code x} without a gradient. */
    public double value(double[] x) {
        double[] g = new double[x.length];
        return evaluate(x, g);
    }
}
