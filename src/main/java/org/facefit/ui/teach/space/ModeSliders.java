package org.facefit.ui.teach.space;

import java.util.Arrays;

import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.PcaSpace;

/**
 * The mean-and-modes stage's state: one coefficient per shown global mode, in standard deviations
 * (within ±{@value #LIMIT}), and the face they make, S = S̄ + Σ c_i √λ_i u_i (Blanz–Vetter; the
 * second paper's §2). No AWT: the sliders of {@link FaceSpaceDialog} write here.
 */
public final class ModeSliders {
    /** The largest coefficient, in standard deviations. */
    public static final double LIMIT = 3;
    /** How many modes get a slider (fewer when the space keeps fewer). */
    public static final int DEFAULT_COUNT = 6;

    private final FaceSpace space;
    private final double[] sd;
    private double[] face;

    public ModeSliders(FaceSpace space, int count) {
        this.space = space;
        this.sd = new double[Math.max(0, Math.min(count, space.global().modeCount()))];
    }

    /** Number of sliders. */
    public int count() { return sd.length; }

    /** Coefficient of mode i in standard deviations. */
    public double get(int i) { return sd[i]; }

    /** Sets mode i's coefficient (standard deviations), clamped to ±{@value #LIMIT}; NaN is refused. */
    public void set(int i, double value) {
        if (Double.isNaN(value)) throw new IllegalArgumentException("mode " + (i + 1) + ": NaN coefficient");
        double v = Math.max(-LIMIT, Math.min(LIMIT, value));
        if (v != sd[i]) face = null;
        sd[i] = v;
    }

    /** All coefficients back to zero: the mean face. */
    public void reset() {
        Arrays.fill(sd, 0);
        face = null;
    }

    /** Whether every coefficient is zero. */
    public boolean atMean() {
        for (double v : sd) if (v != 0) return false;
        return true;
    }

    /** The whole-face positions (#V by 3, shared: callers must not change them). */
    public double[] face() {
        if (face == null) {
            PcaSpace g = space.global();
            double[] c = new double[sd.length];
            for (int i = 0; i < c.length; i++) c[i] = sd[i] * Math.sqrt(g.variance(i));
            double[] out = space.meanFace();
            g.scatter(g.reconstruct(c), out);
            face = out;
        }
        return face;
    }
}
