package org.facefit.ui.compare;

import org.facefit.quality.MappingQuality;

/** Per-triangle distortion measures of a mapping, for the heat-map. */
public enum DistortionMetric {
    /** Sander et al. 2001 L2 stretch, normalised (1 = isometry up to scale). */
    L2_STRETCH("L2 stretch"),
    /** Sander et al. 2001 L∞ stretch Γ, normalised. */
    LINF_STRETCH("L∞ stretch"),
    /** σ1/σ2 of the map's Jacobian (1 = conformal). */
    ANGLE_DISTORTION("angle distortion σ1/σ2");

    private final String label;

    DistortionMetric(String label) { this.label = label; }

    public String label() { return label; }

    @Override public String toString() { return label; }

    /** The measure per measured triangle (the order of the triangles given to the quality meter). */
    public double[] values(MappingQuality q) {
        return switch (this) {
            case L2_STRETCH -> q.triangleStretchL2();
            case LINF_STRETCH -> q.triangleStretchLInf();
            case ANGLE_DISTORTION -> q.triangleAngleDistortion();
        };
    }
}
