package org.facefit.correspond;

import java.util.Objects;

/**
 * A named feature point on the mesh, e.g. a Farkas landmark ({@code "en_l"}, {@code "prn"}) of the
 * generic head. The name may be empty for an unnamed pick.
 */
public record FeaturePoint(String name, SurfacePoint point) {
    public FeaturePoint {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(point, "point");
    }
}
