package org.facefit.landmarks;

/**
 * One FaceFit feature point placed from the landmarks: its name in the default project
 * ({@code ch_r}, {@code eye_l_upper_2}, {@code face_border_mp152}…), its position in photo pixels and
 * a confidence in [0, 1] ({@link PointSuggester} says how it is computed).
 */
public record SuggestedPoint(String name, double x, double y, double confidence) {
    public SuggestedPoint {
        if (!Double.isFinite(x) || !Double.isFinite(y)) throw new IllegalArgumentException(name + ": not finite");
    }
}
