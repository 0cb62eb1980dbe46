package org.facefit.project;

import java.util.Objects;
import org.facefit.correspond.FeatureContour;

/**
 * How the texture is mapped onto the mesh (the paper's §4.3).
 *
 * @param parameterization how the region is flattened: {@code "shape-preserving"} (Floater 1997
 *                         weights, the paper's choice), {@code "mean-value"} (Floater 2003, the default) or
 *                         {@code "uniform"} (Tutte)
 * @param region           the closed contour whose enclosed triangles are mapped (usually the face border)
 * @param interpolateContours whether texture contour points between feature points are interpolated by
 *                         arc length (§4.3); if false only the feature points are constrained
 */
public record MappingOptions(String parameterization, FeatureContour.Name region, boolean interpolateContours) {
    /** The parameterization names a project file may hold. */
    public static final java.util.List<String> PARAMETERIZATIONS = java.util.List.of("shape-preserving", "mean-value", "uniform");

    /**
     * The default flattening: {@code "mean-value"} — what every FaceFit before the option was honoured
     * computed; on the default project it folds fewer face triangles than {@code "shape-preserving"}
     * (286 against 309) with a smaller stretch (L2 5.8 against 17.8), docs/mapping.md.
     */
    public static final String DEFAULT_PARAMETERIZATION = "mean-value";

    public MappingOptions {
        Objects.requireNonNull(parameterization, "parameterization");
        Objects.requireNonNull(region, "region");
        if (!PARAMETERIZATIONS.contains(parameterization)) throw new IllegalArgumentException("unknown parameterization \"" + parameterization + "\" (known: " + String.join(", ", PARAMETERIZATIONS) + ")");
    }

    public static MappingOptions defaults() {
        return new MappingOptions(DEFAULT_PARAMETERIZATION, FeatureContour.Name.FACE_BORDER, true);
    }
}
