package org.facefit.landmarks;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.facefit.correspond.SurfacePoint;

/**
 * Feature points on a head mesh from the points suggested on an image of it: each image point is
 * lifted to the surface under it by a picker. A border point whose ray just misses the silhouette
 * is moved towards the face's centre in {@link #STEP_PX} steps, at most {@link #MAX_SHIFT_PX}.
 */
public final class MeshPointFinder {
    static final double STEP_PX = 0.5;
    static final double MAX_SHIFT_PX = 24;

    /** The surface point under an image position, if any. */
    @FunctionalInterface
    public interface Picker {
        Optional<SurfacePoint> pick(double x, double y);
    }

    private MeshPointFinder() {
    }

    /** Name → surface point for every suggested point that lands on the surface. */
    public static Map<String, SurfacePoint> lift(List<SuggestedPoint> points, Picker picker) {
        double cx = 0, cy = 0;
        for (SuggestedPoint p : points) {
            cx += p.x() / points.size();
            cy += p.y() / points.size();
        }
        Map<String, SurfacePoint> out = new LinkedHashMap<>();
        for (SuggestedPoint p : points) {
            double dx = cx - p.x(), dy = cy - p.y(), len = Math.hypot(dx, dy);
            if (len > 0) {
                dx /= len;
                dy /= len;
            }
            for (double s = 0; s <= MAX_SHIFT_PX; s += STEP_PX) {
                Optional<SurfacePoint> hit = picker.pick(p.x() + s * dx, p.y() + s * dy);
                if (hit.isPresent()) {
                    out.put(p.name(), hit.get());
                    break;
                }
            }
        }
        return out;
    }
}
