package org.facefit.project;

import java.util.List;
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
 * @param fillOutside      the rendering texture outside the face region: {@code "auto"} (the default, for
 *                         photos) fills the pixels only the rest of the head uses that cannot show it
 *                         ({@code texture.RestOfHeadFill}); {@code "off"} renders the texture as it is (a
 *                         scanner's 360° texture, which shows the whole head)
 */
public record MappingOptions(String parameterization, FeatureContour.Name region, boolean interpolateContours, String fillOutside) {
    /** The {@code fillOutside} values a project file may hold. */
    public static final List<String> FILL_OUTSIDE_VALUES = List.of("auto", "off");
    /** The default {@code fillOutside}: fill (a photo shows the head from the front only). */
    public static final String DEFAULT_FILL_OUTSIDE = "auto";

    /** The parameterization names a project file may hold. */
    public static final List<String> PARAMETERIZATIONS = List.of("shape-preserving", "mean-value", "uniform");

    /**
     * The default flattening: {@code "mean-value"} — what every FaceFit before the option was honoured
     * computed; on the default project it folds fewer face triangles than {@code "shape-preserving"}
     * (286 against 309) with a smaller stretch (L2 5.8 against 17.8), docs/mapping.md.
     */
    public static final String DEFAULT_PARAMETERIZATION = "mean-value";

    public MappingOptions {
        Objects.requireNonNull(parameterization, "parameterization");
        Objects.requireNonNull(region, "region");
        if (!PARAMETERIZATIONS.contains(parameterization)) throw new IllegalArgumentException("unknown parameterization \""
                + parameterization + "\" (known: " + String.join(", ", PARAMETERIZATIONS) + ")");
        Objects.requireNonNull(fillOutside, "fillOutside");
        if (!FILL_OUTSIDE_VALUES.contains(fillOutside)) throw new IllegalArgumentException("unknown fillOutside \"" + fillOutside
                + "\" (known: " + String.join(", ", FILL_OUTSIDE_VALUES) + ")");
    }

    /** Options with the default {@code fillOutside} ({@value #DEFAULT_FILL_OUTSIDE}). */
    public MappingOptions(String parameterization, FeatureContour.Name region, boolean interpolateContours) {
        this(parameterization, region, interpolateContours, DEFAULT_FILL_OUTSIDE);
    }

    /** Whether the rendering texture is the photo with the unusable rest-of-head pixels filled. */
    public boolean fillsOutside() { return fillOutside.equals("auto"); }

    /** These options with another {@code fillOutside}. */
    public MappingOptions withFillOutside(String value) {
        return new MappingOptions(parameterization, region, interpolateContours, value);
    }

    public static MappingOptions defaults() {
        return new MappingOptions(DEFAULT_PARAMETERIZATION, FeatureContour.Name.FACE_BORDER, true);
    }
}
