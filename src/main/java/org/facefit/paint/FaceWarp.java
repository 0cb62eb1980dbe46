package org.facefit.paint;

import java.util.ArrayList;
import java.util.List;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.ReferenceModel;

/**
 * Where each texel of the paint layout lies in the photo: a thin-plate spline (Bookstein 1989) through pairs of
 * corresponding points on the contour curves that both portraits draw — the reference face's {@link ContourCurve}s
 * at their texels and the same curves from the photo's MediaPipe landmarks (lid rings 0, brow centre lines, the
 * nose's lower outline, the lips' outer borders, the face silhouette). Open curves are resampled by arc length from
 * the end nearer the face's right (texture x, the photo's {@link FaceFrame} u both grow towards the face's left);
 * closed curves at equal angles round their centroid, so no point-to-point labelling is needed. The map is the
 * analogy's position guide ({@link AnalogyGuide}): it tells which part of the photo a texel is analogous to.
 */
public final class FaceWarp {
    /** Points per open curve. */
    static final int OPEN_SAMPLES = 7;
    /** Points per eye opening (angles round its centroid). */
    static final int EYE_SAMPLES = 12;
    /** Points on the face outline. */
    static final int BORDER_SAMPLES = 24;
    /** Spline regularisation λ (in eye distances squared): a little smoothing against landmark noise. */
    static final double LAMBDA = 1e-3;

    private FaceWarp() {
    }

    /**
     * The photo position (x, y interleaved, in the photo's pixels) of every texel.
     *
     * @param layout the texture layout
     * @param ref    the reference face (its curves' vertex chains)
     * @param xy     the photo's landmarks, x, y in pixels interleaved
     */
    public static float[] of(TextureLayout layout, ReferenceModel ref, double[] xy) {
        MediaPipeRegions mp = MediaPipeRegions.embedded();
        FaceFrame f = FaceFrame.of(xy);
        List<double[]> tex = new ArrayList<>(), photo = new ArrayList<>();
        pair(tex, photo, closed(texture(layout, ref, ContourCurve.LEFT_EYE), EYE_SAMPLES),
                closed(frame(f, PhotoPortrait.points(xy, mp.ring("leftEyeLower0", "leftEyeUpper0"))), EYE_SAMPLES));
        pair(tex, photo, closed(texture(layout, ref, ContourCurve.RIGHT_EYE), EYE_SAMPLES),
                closed(frame(f, PhotoPortrait.points(xy, mp.ring("rightEyeLower0", "rightEyeUpper0"))), EYE_SAMPLES));
        pair(tex, photo, open(texture(layout, ref, ContourCurve.LEFT_EYEBROW)),
                open(frame(f, PhotoPortrait.browCentre(xy, mp.get("leftEyebrowUpper"), mp.get("leftEyebrowLower")))));
        pair(tex, photo, open(texture(layout, ref, ContourCurve.RIGHT_EYEBROW)),
                open(frame(f, PhotoPortrait.browCentre(xy, mp.get("rightEyebrowUpper"), mp.get("rightEyebrowLower")))));
        pair(tex, photo, open(texture(layout, ref, ContourCurve.NOSE)),
                open(frame(f, PhotoPortrait.points(xy, new int[] {98, 97, 2, 326, 327}))));
        pair(tex, photo, open(texture(layout, ref, ContourCurve.UPPER_LIP)),
                open(frame(f, PhotoPortrait.points(xy, PhotoPortrait.upperLip(mp)))));
        pair(tex, photo, open(texture(layout, ref, ContourCurve.LOWER_LIP)),
                open(frame(f, PhotoPortrait.points(xy, PhotoPortrait.lowerLip(mp)))));
        pair(tex, photo, closed(texture(layout, ref, ContourCurve.FACE_BORDER), BORDER_SAMPLES),
                closed(frame(f, PhotoPortrait.points(xy, mp.get("silhouette"))), BORDER_SAMPLES));
        double scale = eyeScale(tex);
        double[][] w = solve(tex, photo, scale);
        int width = layout.width(), height = layout.height();
        float[] out = new float[2 * width * height];
        int n = tex.size();
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                double px = (x + 0.5) / scale, py = (y + 0.5) / scale;
                double u = w[0][n] + w[0][n + 1] * px + w[0][n + 2] * py;
                double v = w[1][n] + w[1][n + 1] * px + w[1][n + 2] * py;
                for (int k = 0; k < n; k++) {
                    double k0 = kernel(px - tex.get(k)[0] / scale, py - tex.get(k)[1] / scale);
                    u += w[0][k] * k0;
                    v += w[1][k] * k0;
                }
                double[] p = f.offset(f.ox(), f.oy(), u, v);
                out[2 * (y * width + x)] = (float) p[0];
                out[2 * (y * width + x) + 1] = (float) p[1];
            }
        }
        return out;
    }

    private static void pair(List<double[]> tex, List<double[]> photo, List<double[]> t, List<double[]> p) {
        tex.addAll(t);
        photo.addAll(p);
    }

    /** A scale of the texture points (their spread) so that the spline's system is well conditioned. */
    private static double eyeScale(List<double[]> pts) {
        double x0 = Double.POSITIVE_INFINITY, x1 = -x0;
        for (double[] p : pts) {
            x0 = Math.min(x0, p[0]);
            x1 = Math.max(x1, p[0]);
        }
        return Math.max(1, (x1 - x0) / 2);
    }

    /** Spline coefficients for u (row 0) and v (row 1): n kernel weights, then the affine part (1, x, y). */
    private static double[][] solve(List<double[]> tex, List<double[]> photo, double scale) {
        int n = tex.size();
        DMatrixRMaj l = new DMatrixRMaj(n + 3, n + 3);
        DMatrixRMaj rhs = new DMatrixRMaj(n + 3, 2);
        for (int i = 0; i < n; i++) {
            double xi = tex.get(i)[0] / scale, yi = tex.get(i)[1] / scale;
            for (int j = 0; j < n; j++) {
                l.set(i, j, kernel(xi - tex.get(j)[0] / scale, yi - tex.get(j)[1] / scale));
            }
            l.add(i, i, LAMBDA);
            l.set(i, n, 1);
            l.set(i, n + 1, xi);
            l.set(i, n + 2, yi);
            l.set(n, i, 1);
            l.set(n + 1, i, xi);
            l.set(n + 2, i, yi);
            rhs.set(i, 0, photo.get(i)[0]);
            rhs.set(i, 1, photo.get(i)[1]);
        }
        LinearSolverDense<DMatrixRMaj> solver = LinearSolverFactory_DDRM.lu(n + 3);
        if (!solver.setA(l)) throw new PaintInputException("photo: the landmarks' curves are degenerate");
        DMatrixRMaj sol = new DMatrixRMaj(n + 3, 2);
        solver.solve(rhs, sol);
        double[][] w = new double[2][n + 3];
        for (int i = 0; i < n + 3; i++) {
            w[0][i] = sol.get(i, 0);
            w[1][i] = sol.get(i, 1);
        }
        return w;
    }

    /** The thin-plate kernel r² log r. */
    private static double kernel(double dx, double dy) {
        double r2 = dx * dx + dy * dy;
        return r2 < 1e-12 ? 0 : 0.5 * r2 * Math.log(r2);
    }

    private static double[] texture(TextureLayout layout, ReferenceModel ref, ContourCurve c) {
        int[] chain = ref.curve(c);
        double[] p = new double[2 * chain.length];
        int k = 0;
        for (int v : chain) {
            double[] t = layout.texel(v);
            if (!Double.isFinite(t[0]) || !Double.isFinite(t[1])) continue;
            p[k++] = t[0];
            p[k++] = t[1];
        }
        return java.util.Arrays.copyOf(p, k);
    }

    /** Photo points in the face frame (u, v). */
    private static double[] frame(FaceFrame f, double[] p) {
        double[] out = new double[p.length];
        for (int i = 0; i < p.length; i += 2) {
            out[i] = f.u(p[i], p[i + 1]);
            out[i + 1] = f.v(p[i], p[i + 1]);
        }
        return out;
    }

    /** An open polyline resampled by arc length from its end with the smaller x. */
    static List<double[]> open(double[] p) {
        int n = p.length / 2;
        double[] q = p;
        if (p[0] > p[2 * n - 2]) {
            q = new double[p.length];
            for (int i = 0; i < n; i++) {
                q[2 * i] = p[2 * (n - 1 - i)];
                q[2 * i + 1] = p[2 * (n - 1 - i) + 1];
            }
        }
        double[] r = PhotoPortrait.resample(q, OPEN_SAMPLES);
        List<double[]> out = new ArrayList<>();
        for (int i = 0; i < OPEN_SAMPLES; i++) out.add(new double[] {r[2 * i], r[2 * i + 1]});
        return out;
    }

    /** A closed polygon's farthest crossing with rays from its centroid at {@code count} equal angles. */
    static List<double[]> closed(double[] p, int count) {
        int n = p.length / 2;
        double cx = 0, cy = 0;
        for (int i = 0; i < n; i++) {
            cx += p[2 * i];
            cy += p[2 * i + 1];
        }
        cx /= n;
        cy /= n;
        List<double[]> out = new ArrayList<>();
        for (int k = 0; k < count; k++) {
            double a = 2 * Math.PI * k / count, dx = Math.cos(a), dy = Math.sin(a), best = 0;
            for (int i = 0; i < n; i++) {
                int j = (i + 1) % n;
                double ax = p[2 * i] - cx, ay = p[2 * i + 1] - cy, bx = p[2 * j] - cx, by = p[2 * j + 1] - cy;
                double ex = bx - ax, ey = by - ay, den = dx * ey - dy * ex;
                if (Math.abs(den) < 1e-12) continue;
                double t = (ax * ey - ay * ex) / den, s = (ax * dy - ay * dx) / den;
                if (t > best && s >= 0 && s <= 1) best = t;
            }
            out.add(new double[] {cx + best * dx, cy + best * dy});
        }
        return out;
    }
}
