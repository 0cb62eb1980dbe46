package org.facefit.correspond;

import java.util.List;
import java.util.Objects;

/**
 * A named contour of a facial feature: an ordered list of correspondence ids, open or closed
 * (a closed contour joins its last point back to its first).
 *
 * <p>Orientation convention: a closed contour turns the same way on the mesh seen from the front of
 * the face and on the texture as the image is shown (so its signed area in mesh (x, y) and in texture
 * (x, -y) has the same sign). The contours of the embedded head and default project all turn
 * clockwise seen from the front, the way the head's mouth and eye boundary loops run.
 */
public record FeatureContour(Name name, boolean closed, List<Integer> ids) {
    /** The contours FaceFit knows (nose and ears later). */
    public enum Name { MOUTH_OUTER, MOUTH_INNER, LEFT_EYE, RIGHT_EYE, FACE_BORDER, NOSE, LEFT_EAR, RIGHT_EAR }

    public FeatureContour {
        Objects.requireNonNull(name, "name");
        ids = List.copyOf(ids);
        if (ids.size() != ids.stream().distinct().count()) throw new IllegalArgumentException(name + ": a correspondence id repeats");
        if (closed && ids.size() < 3) throw new IllegalArgumentException(name + ": a closed contour needs at least 3 points");
    }

    public int size() { return ids.size(); }

    /**
     * Whether this contour is drawn on the surface rather than around an opening: the lips' outline
     * {@link Name#MOUTH_OUTER} (the paper's upper and lower mouth curves, §4.4 Fig. 6). Such a contour
     * bounds no hole of the mapped region; its feature points are interior point constraints.
     */
    public boolean isOutline() { return name == Name.MOUTH_OUTER; }

    /** The same contour with another list of ids. */
    public FeatureContour withIds(List<Integer> newIds) { return new FeatureContour(name, closed, newIds); }

    /** This contour's correspondences in contour order; throws if an id is missing. */
    public List<Correspondence> resolve(Correspondences all) {
        return ids.stream().map(all::byId).toList();
    }
}
