package org.facefit.landmarks;

import java.util.List;
import java.util.Optional;

/**
 * What the landmark pipeline found on a photo: the landmarks of the largest face (if any) and the
 * detections of every other face, largest first.
 */
public record LandmarkResult(int width, int height, Optional<FaceLandmarks> face, List<Detection> others) {
    public static final String NO_FACE = "no face found";

    public LandmarkResult {
        others = List.copyOf(others);
    }

    public boolean found() { return face.isPresent(); }

    /** The landmarks; throws {@link NoFaceException} with {@value #NO_FACE} when there is none. */
    public FaceLandmarks require() {
        return face.orElseThrow(NoFaceException::new);
    }
}
