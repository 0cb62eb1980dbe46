package org.facefit.param;

import java.util.ArrayList;
import java.util.List;

/**
 * The texture polygon as a linear function of the texture control points: {@code T_poly = C · T_ctrl}
 * (#polygon vertices by #controls, at most two entries a row). FaceFit paper §4.3: "the other points
 * on the texture contour are obtained by interpolation based on the known feature points" — here
 * piecewise linearly by the 3D chord length of the mesh contour between consecutive feature points.
 *
 * <p>Polygon vertices are numbered loop after loop (as passed), controls likewise.
 */
public final class ContourInterpolation {
    private final int controls;
    private final int[] ctrlA, ctrlB;
    private final double[] weightB;

    private ContourInterpolation(int controls, int[] ctrlA, int[] ctrlB, double[] weightB) {
        this.controls = controls;
        this.ctrlA = ctrlA;
        this.ctrlB = ctrlB;
        this.weightB = weightB;
    }

    /** Every polygon vertex is its own control point. */
    public static ContourInterpolation identity(int n) {
        int[] id = new int[n];
        for (int i = 0; i < n; i++) id[i] = i;
        return new ContourInterpolation(n, id, id.clone(), new double[n]);
    }

    /**
     * Chord-length interpolation along closed loops.
     *
     * @param positions       #V by 3 mesh positions
     * @param loops           the contour loops (vertex ids)
     * @param controlsOnLoops per loop, strictly increasing indices into that loop of its control
     *                        points (at least one); controls are numbered loop by loop in this order
     */
    public static ContourInterpolation chordLength(double[] positions, List<int[]> loops, List<int[]> controlsOnLoops) {
        if (loops.size() != controlsOnLoops.size()) throw new IllegalArgumentException(loops.size() + " loops but " + controlsOnLoops.size()
                + " control lists");
        int total = 0;
        for (int[] l : loops) total += l.length;
        int[] ca = new int[total], cb = new int[total];
        double[] wb = new double[total];
        int row = 0, ctrlBase = 0;
        for (int li = 0; li < loops.size(); li++) {
            int[] loop = loops.get(li);
            int[] ctl = controlsOnLoops.get(li);
            if (ctl.length == 0) throw new IllegalArgumentException("loop " + li + " has no control point");
            for (int k = 0; k < ctl.length; k++) {
                if (ctl[k] < 0 || ctl[k] >= loop.length || (k > 0 && ctl[k] <= ctl[k - 1])) {
                    throw new IllegalArgumentException("loop " + li + ": control indices must increase within 0.." + (loop.length - 1));
                }
            }
            int n = loop.length;
            // arc length from each loop vertex back to loop start
            double[] s = new double[n + 1];
            for (int k = 0; k < n; k++) s[k + 1] = s[k] + BoundaryMapping.dist(positions, loop[k], loop[(k + 1) % n]);
            double len = s[n];
            for (int k = 0; k < n; k++) {
                // the controls before (a) and after (b) position k, cyclically
                int ia = ctl.length - 1;
                for (int m = 0; m < ctl.length; m++) if (ctl[m] <= k) ia = m;
                int ib = (ia + 1) % ctl.length;
                double sa = s[ctl[ia]], sb = s[ctl[ib]], sk = s[k];
                if (sk < sa) sk += len;
                if (sb <= sa) sb += len;
                double f = ctl.length == 1 || sb == sa ? 0 : (sk - sa) / (sb - sa);
                ca[row] = ctrlBase + ia;
                cb[row] = ctrlBase + ib;
                wb[row] = f;
                row++;
            }
            ctrlBase += ctl.length;
        }
        return new ContourInterpolation(ctrlBase, ca, cb, wb);
    }

    /**
     * The coarse polygons of {@code mapping.interpolateContours = false} ("only the feature points
     * are constrained"): each loop reduced to its control vertices, in loop order. With
     * {@link #everyVertex} as the control lists, {@link #chordLength} on them is the identity: the
     * texture polygons are the feature points themselves, and the chain vertices between them are
     * mapped like interior vertices.
     */
    public static List<int[]> featurePolygons(List<int[]> loops, List<int[]> controlsOnLoops) {
        if (loops.size() != controlsOnLoops.size()) throw new IllegalArgumentException(loops.size() + " loops but " + controlsOnLoops.size()
                + " control lists");
        List<int[]> out = new ArrayList<>();
        for (int l = 0; l < loops.size(); l++) {
            int[] loop = loops.get(l), ctl = controlsOnLoops.get(l);
            int[] coarse = new int[ctl.length];
            for (int k = 0; k < ctl.length; k++) coarse[k] = loop[ctl[k]];
            out.add(coarse);
        }
        return out;
    }

    /** Per loop the indices 0 … n−1: every loop vertex a control. */
    public static List<int[]> everyVertex(List<int[]> loops) {
        List<int[]> out = new ArrayList<>();
        for (int[] l : loops) {
            int[] ix = new int[l.length];
            for (int k = 0; k < ix.length; k++) ix[k] = k;
            out.add(ix);
        }
        return out;
    }

    public int polygonVertexCount() { return ctrlA.length; }
    public int controlCount() { return controls; }

    /** Coefficient of control k in polygon vertex p (row p of C). */
    public double coefficient(int p, int k) {
        double c = 0;
        if (ctrlA[p] == k) c += 1 - weightB[p];
        if (ctrlB[p] == k) c += weightB[p];
        return c;
    }

    /** The polygon (#polygon vertices by 2) from the controls (#controls by 2). */
    public double[] apply(double[] controls2d) {
        if (controls2d.length != 2 * controls) throw new IllegalArgumentException("expected " + 2 * controls + " control coordinates, got "
                + controls2d.length);
        double[] out = new double[2 * ctrlA.length];
        for (int p = 0; p < ctrlA.length; p++) {
            double f = weightB[p];
            out[2 * p] = (1 - f) * controls2d[2 * ctrlA[p]] + f * controls2d[2 * ctrlB[p]];
            out[2 * p + 1] = (1 - f) * controls2d[2 * ctrlA[p] + 1] + f * controls2d[2 * ctrlB[p] + 1];
        }
        return out;
    }

    int ctrlA(int p) { return ctrlA[p]; }
    int ctrlB(int p) { return ctrlB[p]; }
    double weightB(int p) { return weightB[p]; }
}
