package org.facefit.ui.edit;

import java.awt.image.BufferedImage;
import java.util.Optional;

/**
 * Where the three anchors of the point set ({@link AnchorTriangle}: left eye, right eye, mouth centres)
 * belong on a photo, e.g. by a face detector. The texture workspace offers the suggestion when another
 * photo is opened; with none installed the operator drags the anchors.
 */
@FunctionalInterface
public interface AnchorSuggester {
    /** No suggestion. */
    AnchorSuggester NONE = (photo, current) -> Optional.empty();

    /**
     * The anchors {x0, y0, x1, y1, x2, y2} in the photo's pixels, given the current ones (the previous
     * photo's, scaled to this one), or empty when the face is not found.
     */
    Optional<double[]> anchorsFor(BufferedImage photo, double[] current);
}
