package org.facefit.ui.teach.space;

import java.util.Arrays;

import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.PcaSpace;
import org.facefit.facespace.ReferenceModel;

/**
 * The mean-and-modes stage's state: one coefficient per mode, in standard deviations (within
 * ±{@value #LIMIT}), for the global space and for each region's space (the two levels of the second
 * paper's Fig. 2), and the face they make: S = S̄ + Σ c_i √λ_i u_i over the global modes, plus for
 * each region r its modes' change w_r ⊙ Σ c_rk √λ_rk u_rk, faded in by the region's blend weights
 * ({@link ReferenceModel#regionWeights}). One level is <em>selected</em>: {@link #count},
 * {@link #get} and {@link #set} act on it. No AWT: the sliders of {@link FaceSpaceDialog} write here.
 */
public final class ModeSliders {
    /** The largest coefficient, in standard deviations. */
    public static final double LIMIT = 3;
    /** How many modes get a slider by default (fewer when the space keeps fewer). */
    public static final int DEFAULT_COUNT = 6;

    private final FaceSpace space;
    /** Level 0 the global space, level 1 + r.ordinal() region r. */
    private final double[][] sd;
    private final double[][] weights;
    private int level;
    private double[] face;

    /** Sliders for the first {@code count} global modes only (no regional sliders). */
    public ModeSliders(FaceSpace space, int count) {
        this(space, null, count);
    }

    /**
     * Sliders for the first {@code count} modes of the global space and of every region's space
     * (Integer.MAX_VALUE: every kept mode); regional changes fade in by the reference's weights.
     */
    public ModeSliders(FaceSpace space, ReferenceModel reference, int count) {
        this.space = space;
        FaceRegion[] rs = FaceRegion.values();
        sd = new double[1 + rs.length][];
        weights = new double[1 + rs.length][];
        sd[0] = new double[Math.max(0, Math.min(count, space.global().modeCount()))];
        for (FaceRegion r : rs) {
            PcaSpace s = space.region(r);
            boolean on = reference != null && s != null;
            sd[1 + r.ordinal()] = new double[on ? Math.max(0, Math.min(count, s.modeCount())) : 0];
            if (on) weights[1 + r.ordinal()] = reference.regionWeights(r, s.vertices());
        }
    }

    /** Selects the level the sliders act on: a region's space, or the global one for null. */
    public void select(FaceRegion region) { level = region == null ? 0 : 1 + region.ordinal(); }

    /** The selected level: a region, or null for the global space. */
    public FaceRegion selected() { return level == 0 ? null : FaceRegion.values()[level - 1]; }

    /** The selected level's space. */
    public PcaSpace selectedSpace() { return level == 0 ? space.global() : space.region(selected()); }

    /** Number of sliders of the selected level. */
    public int count() { return sd[level].length; }

    /** Number of sliders of a level (null: global). */
    public int count(FaceRegion region) { return sd[region == null ? 0 : 1 + region.ordinal()].length; }

    /** Coefficient of mode i of the selected level, in standard deviations. */
    public double get(int i) { return sd[level][i]; }

    /** Sets mode i's coefficient of the selected level (standard deviations), clamped to ±{@value #LIMIT}; NaN is refused. */
    public void set(int i, double value) {
        if (Double.isNaN(value)) throw new IllegalArgumentException("mode " + (i + 1) + ": NaN coefficient");
        double v = Math.max(-LIMIT, Math.min(LIMIT, value));
        if (v != sd[level][i]) face = null;
        sd[level][i] = v;
    }

    /** All coefficients of every level back to zero: the mean face. */
    public void reset() {
        for (double[] a : sd) Arrays.fill(a, 0);
        face = null;
    }

    /** Whether every coefficient of every level is zero. */
    public boolean atMean() {
        for (double[] a : sd) for (double v : a) if (v != 0) return false;
        return true;
    }

    /** The whole-face positions (#V by 3, shared: callers must not change them). */
    public double[] face() {
        if (face == null) {
            PcaSpace g = space.global();
            double[] out = space.meanFace();
            g.scatter(g.reconstruct(scaled(g, sd[0])), out);
            for (FaceRegion r : FaceRegion.values()) {
                double[] c = sd[1 + r.ordinal()];
                if (!any(c)) continue;
                PcaSpace s = space.region(r);
                double[] change = s.reconstruct(scaled(s, c)), mean = s.reconstruct(new double[0]);
                int[] vs = s.vertices();
                double[] w = weights[1 + r.ordinal()];
                for (int i = 0; i < vs.length; i++) {
                    for (int k = 0; k < 3; k++) out[3 * vs[i] + k] += w[i] * (change[3 * i + k] - mean[3 * i + k]);
                }
            }
            face = out;
        }
        return face;
    }

    private static double[] scaled(PcaSpace s, double[] sdUnits) {
        double[] c = new double[sdUnits.length];
        for (int i = 0; i < c.length; i++) c[i] = sdUnits[i] * Math.sqrt(s.variance(i));
        return c;
    }

    private static boolean any(double[] a) {
        for (double v : a) if (v != 0) return true;
        return false;
    }
}
