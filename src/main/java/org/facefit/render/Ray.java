package org.facefit.render;

import org.joml.Vector3f;
import org.joml.Vector3fc;

/**
 * A picking ray in model space: {@code origin + t * direction}, {@code t >= 0}; the direction is unit
 * length. Feed it to JOML's {@code Intersectionf.intersectRayTriangle}.
 */
public record Ray(Vector3fc origin, Vector3fc direction) {
    public Ray {
        origin = new Vector3f(origin);
        direction = new Vector3f(direction).normalize();
    }

    /** The point at parameter {@code t}, written into {@code dest}. */
    public Vector3f pointAt(float t, Vector3f dest) {
        return dest.set(direction).mul(t).add(origin);
    }
}
