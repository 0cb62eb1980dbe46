package org.facefit.template;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import org.facefit.curve.CurveFrame;
import org.facefit.curve.ParabolicCurve3D;

/** Shared state of the templates: a frame, L, and per curve slot w, h and a range [u0, u1]. */
abstract class AbstractTemplate implements FeatureTemplate {
    protected CurveFrame frame;
    protected double halfWidth;
    protected final String[] slotNames;
    protected final double[] w, h, u0, u1;

    AbstractTemplate(CurveFrame frame, double halfWidth, String[] slotNames, double[] u0, double[] u1) {
        this.frame = Objects.requireNonNull(frame, "frame");
        checkHalfWidth(halfWidth);
        this.halfWidth = halfWidth;
        this.slotNames = slotNames.clone();
        this.w = new double[slotNames.length];
        this.h = new double[slotNames.length];
        this.u0 = u0.clone();
        this.u1 = u1.clone();
    }

    AbstractTemplate(AbstractTemplate o) {
        this.frame = o.frame;
        this.halfWidth = o.halfWidth;
        this.slotNames = o.slotNames.clone();
        this.w = o.w.clone();
        this.h = o.h.clone();
        this.u0 = o.u0.clone();
        this.u1 = o.u1.clone();
    }

    private static void checkHalfWidth(double l) {
        if (!(l > 0) || !Double.isFinite(l)) throw new IllegalArgumentException(
                "template half-width L must be positive and finite, got " + l);
    }

    /** Slot indices of the current curves, in order. */
    protected abstract int[] activeSlots();

    /** Slots that must receive the same w and h as the given one (closed mouth). */
    protected int[] tiedSlots(int slot) { return new int[] {slot}; }

    /** Display name of a slot among the current curves. */
    protected String nameOf(int slot) { return slotNames[slot]; }

    @Override public CurveFrame frame() { return frame; }

    @Override public void setFrame(CurveFrame f) { this.frame = Objects.requireNonNull(f, "frame"); }

    @Override public double halfWidth() { return halfWidth; }

    @Override public void setHalfWidth(double l) {
        checkHalfWidth(l);
        this.halfWidth = l;
    }

    @Override public List<String> curveNames() {
        List<String> out = new ArrayList<>();
        for (int s : activeSlots()) out.add(nameOf(s));
        return List.copyOf(out);
    }

    @Override public List<ParabolicCurve3D> curves() {
        List<ParabolicCurve3D> out = new ArrayList<>();
        for (int s : activeSlots()) out.add(curveOfSlot(s));
        return List.copyOf(out);
    }

    protected ParabolicCurve3D curveOfSlot(int s) {
        return new ParabolicCurve3D(frame, halfWidth, w[s], h[s], u0[s], u1[s]);
    }

    protected int slot(String name) {
        for (int s : activeSlots()) if (nameOf(s).equals(name)) return s;
        throw new IllegalArgumentException("no curve '" + name + "' in this " + kind() + " template; curves: " + curveNames());
    }

    @Override public ParabolicCurve3D curve(String name) { return curveOfSlot(slot(name)); }

    @Override public void setCurveHeights(String name, double wv, double hv) {
        if (!Double.isFinite(wv) || !Double.isFinite(hv)) throw new IllegalArgumentException("curve heights must be finite");
        for (int s : tiedSlots(slot(name))) { w[s] = wv; h[s] = hv; }
    }

    @Override public List<String> parameterNames() {
        List<String> out = new ArrayList<>();
        out.add("L");
        for (String c : curveNames()) { out.add("w_" + c); out.add("h_" + c); }
        return List.copyOf(out);
    }

    @Override public double[] parameters() {
        int[] a = activeSlots();
        double[] p = new double[1 + 2 * a.length];
        p[0] = halfWidth;
        for (int i = 0; i < a.length; i++) { p[1 + 2 * i] = w[a[i]]; p[2 + 2 * i] = h[a[i]]; }
        return p;
    }

    @Override public void setParameters(double[] p) {
        int[] a = activeSlots();
        if (p.length != 1 + 2 * a.length) throw new IllegalArgumentException(kind() + " template has " + (1 + 2 * a.length) + " parameters "
                + parameterNames() + ", got " + p.length);
        for (double v : p) if (!Double.isFinite(v)) throw new IllegalArgumentException("template parameters must be finite: "
                + Arrays.toString(p));
        setHalfWidth(p[0]);
        for (int i = 0; i < a.length; i++) setCurveHeights(nameOf(a[i]), p[1 + 2 * i], p[2 + 2 * i]);
    }

    @Override public double parameter(String name) {
        int i = parameterNames().indexOf(name);
        if (i < 0) throw new IllegalArgumentException("no parameter '" + name + "'; parameters: " + parameterNames());
        return parameters()[i];
    }

    @Override public void setParameter(String name, double value) {
        int i = parameterNames().indexOf(name);
        if (i < 0) throw new IllegalArgumentException("no parameter '" + name + "'; parameters: " + parameterNames());
        double[] p = parameters();
        p[i] = value;
        setParameters(p);
    }

    @Override public String toString() {
        StringBuilder b = new StringBuilder(kind()).append(" template[L=").append(String.format("%.6g", halfWidth));
        for (String c : curveNames()) {
            ParabolicCurve3D k = curve(c);
            b.append(String.format(", %s w=%.5g h=%.5g", c, k.w(), k.h()));
        }
        return b.append(']').toString();
    }
}
