package org.facefit.template;

import org.facefit.curve.CurveFrame;

/**
 * The mouth template of the FaceFit paper §4.4 (Fig. 6): five curves of Eq. 2 sharing one frame and
 * one half-width L (the mouth is 2L wide, corners at t = ±L on the frame's x axis, which runs from
 * the character's right corner ch_r to the left corner ch_l).
 *
 * <ul>
 *   <li>{@code upper1}, {@code upper2}: the PARTIAL curves, the two halves of the upper lip's outer
 *       contour (Cupid's bow): upper1 on the character's right, t ∈ [−L, −aL], from the corner to
 *       the right philtrum peak; upper2 on t ∈ [aL, L], from the left peak to the left corner. The
 *       peak fraction a ({@link #peakFraction()}) is a shape constant, not a parameter; the dip
 *       between the peaks (|t| &lt; aL) is not on any curve;</li>
 *   <li>{@code middle1}: the upper lip's inner contour, {@code middle2}: the lower lip's inner
 *       contour (complete, corner to corner); on the generic head they are the two halves of the
 *       mouth opening's boundary loop;</li>
 *   <li>{@code lower}: the lower lip's outer contour (complete).</li>
 * </ul>
 *
 * <p>Open and closed states: the closed mouth merges middle1 and middle2 into one curve
 * {@code middle} (the paper: "the closed mouth is obtained by merging middle curves 1 and 2 into
 * one single curve"). Closing sets the merged curve to the mean of the two; opening splits it into
 * two equal curves. Parameters, open: {@code [L, w_upper1, h_upper1, w_upper2, h_upper2, w_middle1,
 * h_middle1, w_middle2, h_middle2, w_lower, h_lower]}; closed: the same with {@code w_middle,
 * h_middle} in place of the two middle pairs.
 */
public final class MouthTemplate extends AbstractTemplate {
    public static final String UPPER1 = "upper1", UPPER2 = "upper2", MIDDLE1 = "middle1", MIDDLE2 = "middle2",
            MIDDLE = "middle", LOWER = "lower";
    /** Default peak fraction a: the philtrum peaks at t = ±aL. */
    public static final double DEFAULT_PEAK_FRACTION = 0.25;

    public enum State { OPEN, CLOSED }

    private static final int[] OPEN_SLOTS = {0, 1, 2, 3, 4};
    private static final int[] CLOSED_SLOTS = {0, 1, 2, 4};
    private State state = State.OPEN;

    public MouthTemplate(CurveFrame frame, double halfWidth) {
        super(frame, halfWidth, new String[] {UPPER1, UPPER2, MIDDLE1, MIDDLE2, LOWER},
                new double[] {-1, DEFAULT_PEAK_FRACTION, -1, -1, -1},
                new double[] {-DEFAULT_PEAK_FRACTION, 1, 1, 1, 1});
    }

    private MouthTemplate(MouthTemplate o) {
        super(o);
        this.state = o.state;
    }

    @Override public String kind() { return "mouth"; }

    public State state() { return state; }

    /** Switches state; closing averages middle1 and middle2, opening copies middle into both. */
    public void setState(State s) {
        if (s == state) return;
        if (s == State.CLOSED) {
            w[2] = w[3] = 0.5 * (w[2] + w[3]);
            h[2] = h[3] = 0.5 * (h[2] + h[3]);
        }
        state = s;
    }

    @Override public boolean isOpen() { return state == State.OPEN; }

    @Override public void setOpen(boolean open) { setState(open ? State.OPEN : State.CLOSED); }

    @Override public boolean canClose() { return true; }

    @Override public FeatureTemplate expanded() {
        if (state == State.OPEN) return this;
        MouthTemplate m = copy();
        m.setState(State.OPEN);
        return m;
    }

    /** a: the upper partial curves end at the philtrum peaks t = ∓aL. */
    public double peakFraction() { return u0[1]; }

    /** Sets a ∈ [0, 1). */
    public void setPeakFraction(double a) {
        if (!(a >= 0 && a < 1)) throw new IllegalArgumentException("philtrum peak fraction must lie in [0, 1), got " + a);
        u1[0] = -a;
        u0[1] = a;
    }

    @Override protected int[] activeSlots() { return state == State.OPEN ? OPEN_SLOTS : CLOSED_SLOTS; }

    @Override protected int[] tiedSlots(int slot) {
        return state == State.CLOSED && (slot == 2 || slot == 3) ? new int[] {2, 3} : new int[] {slot};
    }

    @Override protected String nameOf(int slot) {
        return state == State.CLOSED && slot == 2 ? MIDDLE : slotNames[slot];
    }

    @Override public MouthTemplate copy() { return new MouthTemplate(this); }
}
