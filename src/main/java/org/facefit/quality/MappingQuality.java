package org.facefit.quality;

import java.util.Locale;

/**
 * How good a texture mapping is, immutable. Per-triangle arrays (for a heat map) are copied in and
 * out. Built by {@link MappingQualityMeter}.
 *
 * @param featureErrorMeanPx   mean distance, in texture pixels, of the feature vertices' UVs from their texture points
 * @param featureErrorMaxPx    the largest such distance
 * @param flippedTriangles     triangles whose UV orientation is opposite to the majority's
 * @param degenerateTriangles  triangles of (near) zero UV area, |A_uv| below {@link MappingQualityMeter#DEGENERATE_RELATIVE_AREA}
 *                             times the mean
 * @param stretchL2            Sander et al. 2001 L2 stretch over the surface, normalised so an isometry up to scale gives 1
 * @param stretchLInf          Sander et al. 2001 L∞ stretch (worst Γ), same normalisation
 * @param angleDistortionMean  mean of σ1/σ2 (ratio of the singular values of the map's Jacobian; 1 = conformal)
 * @param angleDistortionMax   max of σ1/σ2
 */
public record MappingQuality(
        double featureErrorMeanPx, double featureErrorMaxPx,
        int flippedTriangles, int degenerateTriangles,
        double stretchL2, double stretchLInf,
        double angleDistortionMean, double angleDistortionMax,
        double[] triangleStretchL2, double[] triangleStretchLInf,
        double[] triangleAngleDistortion, boolean[] triangleFlipped) {

    public MappingQuality {
        triangleStretchL2 = triangleStretchL2.clone();
        triangleStretchLInf = triangleStretchLInf.clone();
        triangleAngleDistortion = triangleAngleDistortion.clone();
        triangleFlipped = triangleFlipped.clone();
    }

    /** Per triangle: normalised L2 stretch (∞ where degenerate). */
    @Override public double[] triangleStretchL2() { return triangleStretchL2.clone(); }
    /** Per triangle: normalised Γ (∞ where degenerate). */
    @Override public double[] triangleStretchLInf() { return triangleStretchLInf.clone(); }
    /** Per triangle: σ1/σ2 (∞ where degenerate). */
    @Override public double[] triangleAngleDistortion() { return triangleAngleDistortion.clone(); }
    /** Per triangle: UV orientation flipped. */
    @Override public boolean[] triangleFlipped() { return triangleFlipped.clone(); }

    /** One line for logs and the CLI. */
    public String summary() {
        return String.format(Locale.ROOT,
                "feature error mean %.3f px max %.3f px; flipped %d, degenerate %d; stretch L2 %.4f Linf %.4f; "
                        + "angle distortion mean %.4f max %.4f",
                featureErrorMeanPx, featureErrorMaxPx, flippedTriangles, degenerateTriangles, stretchL2, stretchLInf, angleDistortionMean,
                angleDistortionMax);
    }
}
