package org.facefit.template;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.curve.CurveFrame;
import org.facefit.curve.ParabolicCurve3D;
import org.joml.Vector3d;
import org.joml.Vector3dc;

/**
 * The solve of {@link TemplateFitter}: from an initial frame and half-width L, Levenberg–Marquardt over
 * (L, centre, rotations about the frame's y and z) on the vertical residuals with each curve's (w, h)
 * at their linear least-squares values (variable projection; FaceFit paper §4.4, Eq. 2), numerical
 * Jacobian by central differences; then the template is written and the fit measured.
 */
final class FrameFit {
    private FrameFit() {
    }

    /**
     * Fits {@code template} in place to the points per curve from {@code frame0} and {@code l0}, with at most
     * {@code maxIt} LM iterations (0: the linear (w, h) on the initial frame only).
     */
    static TemplateFitter.Result run(FeatureTemplate template, Map<String, double[]> ppc, CurveFrame frame0, double l0,
            Vector3dc outHint, int maxIt) {
        Map<String, double[]> pts = new LinkedHashMap<>(ppc);
        TemplateFitter.concat(template, pts);
        int m = 0;
        for (double[] p : pts.values()) m += 2 * (p.length / 3);
        if (m == 0) throw new IllegalArgumentException("template fit got no points");
        CurveFrame frame = frame0;
        double l = l0;
        double[] r = new double[m];
        double cost = residuals(frame, l, pts, r, null);
        double lambda = 1e-3;
        int used = 0;
        double[] theta = new double[6];
        double[][] jac = new double[6][m];
        double[] rp = new double[m], rm = new double[m];
        for (int it = 0; it < maxIt; it++) {
            used = it + 1;
            // Jacobian by central differences in θ = (dL, dcx, dcy, dcz [frame axes], ry, rz)
            for (int k = 0; k < 6; k++) {
                double step = k < 4 ? 1e-6 * l : 1e-6;
                Arrays.fill(theta, 0);
                theta[k] = step;
                residuals(perturbFrame(frame, theta, outHint), l + theta[0], pts, rp, null);
                theta[k] = -step;
                residuals(perturbFrame(frame, theta, outHint), l + theta[0], pts, rm, null);
                for (int i = 0; i < m; i++) jac[k][i] = (rp[i] - rm[i]) / (2 * step);
            }
            double[][] jtj = new double[6][6];
            double[] jtr = new double[6];
            for (int a = 0; a < 6; a++) {
                for (int b = a; b < 6; b++) {
                    double s = 0;
                    for (int i = 0; i < m; i++) s += jac[a][i] * jac[b][i];
                    jtj[a][b] = jtj[b][a] = s;
                }
                double s = 0;
                for (int i = 0; i < m; i++) s += jac[a][i] * r[i];
                jtr[a] = s;
            }
            boolean improved = false;
            for (int tries = 0; tries < 12 && !improved; tries++) {
                double[][] aug = new double[6][7];
                for (int a = 0; a < 6; a++) {
                    for (int b = 0; b < 6; b++) aug[a][b] = jtj[a][b];
                    aug[a][a] += lambda * (jtj[a][a] + 1e-12);
                    aug[a][6] = -jtr[a];
                }
                double[] delta = solve6(aug);
                if (delta == null) { lambda *= 10; continue; }
                CurveFrame f2 = perturbFrame(frame, delta, outHint);
                double l2 = l + delta[0];
                if (!(l2 > 0)) { lambda *= 10; continue; }
                double c2 = residuals(f2, l2, pts, rp, null);
                if (c2 < cost) {
                    double gain = (cost - c2) / Math.max(cost, 1e-300);
                    frame = f2;
                    l = l2;
                    System.arraycopy(rp, 0, r, 0, m);
                    cost = c2;
                    lambda = Math.max(lambda / 10, 1e-12);
                    improved = true;
                    if (gain < TemplateFitter.COST_TOL) it = maxIt;
                } else {
                    lambda *= 10;
                }
            }
            if (!improved) break;
        }
        // write the template
        template.setFrame(frame);
        template.setHalfWidth(l);
        Map<String, double[]> wh = new LinkedHashMap<>();
        residuals(frame, l, pts, r, wh);
        for (Map.Entry<String, double[]> e : wh.entrySet()) template.setCurveHeights(e.getKey(), e.getValue()[0], e.getValue()[1]);
        if (template instanceof MouthTemplate mouth) setPeakFraction(mouth, pts);
        return measure(template, pts, used);
    }

    private static void setPeakFraction(MouthTemplate mouth, Map<String, double[]> pts) {
        double sum = 0;
        int count = 0;
        double[] loc = new double[3];
        CurveFrame f = mouth.frame();
        double l = mouth.halfWidth();
        for (String name : new String[] {MouthTemplate.UPPER1, MouthTemplate.UPPER2}) {
            double[] p = pts.get(name);
            if (p == null || p.length == 0) continue;
            double inner = Double.POSITIVE_INFINITY;
            for (int i = 0; i < p.length / 3; i++) {
                f.toLocal(p[3 * i], p[3 * i + 1], p[3 * i + 2], loc, 0);
                inner = Math.min(inner, Math.abs(loc[0]) / l);
            }
            sum += inner;
            count++;
        }
        if (count > 0) mouth.setPeakFraction(Math.max(0, Math.min(0.95, sum / count)));
    }

    private static TemplateFitter.Result measure(FeatureTemplate t, Map<String, double[]> pts, int used) {
        double s = 0, max = 0;
        int n = 0;
        for (Map.Entry<String, double[]> e : pts.entrySet()) {
            ParabolicCurve3D c = t.curve(e.getKey());
            double[] p = e.getValue();
            for (int i = 0; i < p.length / 3; i++) {
                double d = c.distance(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
                s += d * d;
                max = Math.max(max, d);
                n++;
            }
        }
        return new TemplateFitter.Result(Math.sqrt(s / Math.max(n, 1)), max, used);
    }

    /** The frame moved by θ: centre += θ1..3 along the frame's axes, X rotated by (0, θ4, θ5), gauge re-fixed. */
    private static CurveFrame perturbFrame(CurveFrame f, double[] theta, Vector3dc outHint) {
        double[] c = new double[3];
        f.toWorld(theta[1], theta[2], theta[3], c, 0);
        CurveFrame r = f.rotatedLocal(0, theta[4], theta[5]);
        // back to the gauge fixed by the hint (composed rotations would twist about x)
        return CurveFrame.fromXAxis(new Vector3d(c[0], c[1], c[2]), r.xAxis(new Vector3d()), outHint);
    }

    /**
     * Vertical residuals (b − wφ(a), c − hφ(a)) with (w, h) of each curve at their linear least-squares
     * values; returns the cost Σr²; if {@code wh} is non-null it receives the (w, h) per curve.
     */
    private static double residuals(CurveFrame f, double l, Map<String, double[]> pts, double[] r, Map<String, double[]> wh) {
        double[] loc = new double[3];
        int k = 0;
        double cost = 0;
        for (Map.Entry<String, double[]> e : pts.entrySet()) {
            double[] p = e.getValue();
            int n = p.length / 3;
            double spp = 0, spb = 0, spc = 0;
            for (int i = 0; i < n; i++) {
                f.toLocal(p[3 * i], p[3 * i + 1], p[3 * i + 2], loc, 0);
                double u = loc[0] / l, phi = 1 - u * u;
                spp += phi * phi;
                spb += phi * loc[1];
                spc += phi * loc[2];
            }
            double w = spp > 0 ? spb / spp : 0, h = spp > 0 ? spc / spp : 0;
            if (wh != null) wh.put(e.getKey(), new double[] {w, h});
            for (int i = 0; i < n; i++) {
                f.toLocal(p[3 * i], p[3 * i + 1], p[3 * i + 2], loc, 0);
                double u = loc[0] / l, phi = 1 - u * u;
                double rb = loc[1] - w * phi, rc = loc[2] - h * phi;
                r[k++] = rb;
                r[k++] = rc;
                cost += rb * rb + rc * rc;
            }
        }
        return cost;
    }

    /** Gaussian elimination with partial pivoting on a 6×7 augmented system; null if singular. */
    private static double[] solve6(double[][] a) {
        int n = 6;
        for (int col = 0; col < n; col++) {
            int piv = col;
            for (int row = col + 1; row < n; row++) if (Math.abs(a[row][col]) > Math.abs(a[piv][col])) piv = row;
            if (Math.abs(a[piv][col]) < 1e-300) return null;
            double[] tmp = a[col]; a[col] = a[piv]; a[piv] = tmp;
            for (int row = col + 1; row < n; row++) {
                double fct = a[row][col] / a[col][col];
                for (int c = col; c <= n; c++) a[row][c] -= fct * a[col][c];
            }
        }
        double[] x = new double[n];
        for (int row = n - 1; row >= 0; row--) {
            double s = a[row][n];
            for (int c = row + 1; c < n; c++) s -= a[row][c] * x[c];
            x[row] = s / a[row][row];
        }
        for (double v : x) if (!Double.isFinite(v)) return null;
        return x;
    }
}
