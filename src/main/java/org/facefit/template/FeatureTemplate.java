package org.facefit.template;

import java.util.List;
import org.facefit.curve.CurveFrame;
import org.facefit.curve.ParabolicCurve3D;

/**
 * A deformable 3D template of a facial feature (FaceFit paper §4.4): a few parabolic curves of
 * Eq. 2 ({@link ParabolicCurve3D}) that share one {@link CurveFrame} and one half-width L.
 *
 * <p>The parameter vector is small and named: {@code [L, w_<curve>, h_<curve>, …]} in the order of
 * {@link #parameterNames()}. The frame is not part of the vector; it has its own getter and setter.
 * Templates are mutable (a drag changes them live); {@link #copy()} gives an independent one.
 */
public interface FeatureTemplate {

    /** "mouth" or "eye". */
    String kind();

    CurveFrame frame();

    void setFrame(CurveFrame frame);

    /** L, the half-width (see {@link ParabolicCurve3D}'s convention). */
    double halfWidth();

    void setHalfWidth(double halfWidth);

    /** Names of the current curves, in order (e.g. upper1, upper2, middle1, middle2, lower). */
    List<String> curveNames();

    /** The current curves, in the order of {@link #curveNames()}. */
    List<ParabolicCurve3D> curves();

    /** The curve of that name, or an IllegalArgumentException naming the valid ones. */
    ParabolicCurve3D curve(String name);

    /** Sets w and h of one curve. */
    void setCurveHeights(String name, double w, double h);

    /** {@code ["L", "w_<c>", "h_<c>", …]} for the current curves. */
    List<String> parameterNames();

    /** A fresh vector in the order of {@link #parameterNames()}. */
    double[] parameters();

    /** Sets all parameters from a vector in the order of {@link #parameterNames()}. */
    void setParameters(double[] values);

    double parameter(String name);

    void setParameter(String name, double value);

    /**
     * Contour points of all curves, each sampled at {@code pointsPerCurve} points equally spaced in
     * arc length: (#curves · pointsPerCurve) by 3, flat, curve after curve.
     */
    default double[] sampleContour(int pointsPerCurve) {
        List<ParabolicCurve3D> cs = curves();
        double[] out = new double[3 * pointsPerCurve * cs.size()];
        for (int i = 0; i < cs.size(); i++) {
            double[] s = cs.get(i).sampleByArcLength(pointsPerCurve);
            System.arraycopy(s, 0, out, 3 * pointsPerCurve * i, s.length);
        }
        return out;
    }

    /** An independent copy. */
    FeatureTemplate copy();

    /**
     * Whether the feature is open (§4.4: the open mouth has five curves, the closed one merges the
     * middle curves 1 and 2). Templates that have no closed state are always open.
     */
    default boolean isOpen() { return true; }

    /**
     * Opens or closes the feature, converting the parameters: closing sets the merged curve to the
     * mean of the two it replaces, opening splits it into two equal curves (the shape is unchanged).
     * An IllegalArgumentException for templates that cannot be closed.
     */
    default void setOpen(boolean open) {
        if (!open) throw new IllegalArgumentException("the " + kind() + " template cannot be closed (only the mouth)");
    }

    /** Whether {@link #setOpen}(false) is possible. */
    default boolean canClose() { return false; }

    /**
     * This template with every curve separate: itself when open; a closed mouth as an open copy whose
     * two middle curves are equal. The deformation ({@link TemplateApplier}) binds contour vertices
     * to the separate curves, so one precomputation serves both states.
     */
    default FeatureTemplate expanded() { return this; }
}
