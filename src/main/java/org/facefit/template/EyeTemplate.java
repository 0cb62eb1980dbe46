package org.facefit.template;

import org.facefit.curve.CurveFrame;

/**
 * The open-eye template of the FaceFit paper §4.4 (Fig. 7): two complete curves of Eq. 2, the
 * upper and the lower lid, each from one eye corner (t = −L) to the other (t = +L). The frame's x
 * axis runs along the eye from corner to corner (the fitter orients it along the head's +x).
 * Parameters: {@code [L, w_upper, h_upper, w_lower, h_lower]}.
 */
public final class EyeTemplate extends AbstractTemplate {
    public static final String UPPER = "upper", LOWER = "lower";
    private static final int[] SLOTS = {0, 1};

    public EyeTemplate(CurveFrame frame, double halfWidth) {
        super(frame, halfWidth, new String[] {UPPER, LOWER}, new double[] {-1, -1}, new double[] {1, 1});
    }

    private EyeTemplate(EyeTemplate o) { super(o); }

    @Override public String kind() { return "eye"; }

    @Override protected int[] activeSlots() { return SLOTS; }

    @Override public EyeTemplate copy() { return new EyeTemplate(this); }
}
