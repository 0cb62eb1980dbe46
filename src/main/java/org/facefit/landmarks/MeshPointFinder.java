package org.facefit.landmarks;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.facefit.correspond.SurfacePoint;

/**
 * Feature points on a head mesh from the points suggested on an image of it: each image point is
 * lifted to the surface under it by a picker. Lid and lip points lie on the rim of an opening, where
 * the ray may pass through the opening and hit the inside of the head: of the hits within
 * {@link #RADIUS_PX} of the point, only those within the depth tolerance of the front-most one count,
 * and the one nearest the point is taken. A border point whose neighbourhood misses the silhouette
 * is moved towards the face's centre in {@link #STEP_PX} steps, at most {@link #MAX_SHIFT_PX}.
 */
public final class MeshPointFinder {
    static final double STEP_PX = 0.5;
    static final double MAX_SHIFT_PX = 24;
    static final int RADIUS_PX = 4;

    /** A surface point and its distance from the camera along the ray. */
    public record Pick(SurfacePoint point, double depth) {
    }

    /** The vertex of an opening's rim (mouth, eye) nearest an image position, if one is close enough. */
    @FunctionalInterface
    public interface RimSnapper {
        Optional<SurfacePoint> rim(double x, double y);
    }

    /** The surface point under an image position, if any. */
    @FunctionalInterface
    public interface Picker {
        Optional<Pick> pick(double x, double y);
    }

    private MeshPointFinder() {
    }

    /**
     * Name → surface point for every suggested point that lands on the surface.
     *
     * @param depthTolerance how far behind the front-most hit around a point a hit may be (mesh units)
     */
    public static Map<String, SurfacePoint> lift(List<SuggestedPoint> points, Picker picker, double depthTolerance) {
        return lift(points, picker, depthTolerance, (x, y) -> Optional.empty());
    }

    /**
     * The same, lid and lip points ({@link FeatureMap#onOpeningRim}) first snapped to the rim of the
     * mesh's opening they lie on, when the mesh has openings: the lid margin and the lips' meeting line
     * are the rims of the eye and mouth openings, which may lie deeper than the surface the camera sees.
     */
    public static Map<String, SurfacePoint> lift(List<SuggestedPoint> points, Picker picker, double depthTolerance, RimSnapper rims) {
        double cx = 0, cy = 0;
        for (SuggestedPoint p : points) {
            cx += p.x() / points.size();
            cy += p.y() / points.size();
        }
        Map<String, SurfacePoint> out = new LinkedHashMap<>();
        for (SuggestedPoint p : points) {
            if (FeatureMap.onOpeningRim(p.name())) {
                Optional<SurfacePoint> rim = rims.rim(p.x(), p.y());
                if (rim.isPresent()) {
                    out.put(p.name(), rim.get());
                    continue;
                }
            }
            double dx = cx - p.x(), dy = cy - p.y(), len = Math.hypot(dx, dy);
            if (len > 0) {
                dx /= len;
                dy /= len;
            }
            for (double s = 0; s <= MAX_SHIFT_PX; s += STEP_PX) {
                Optional<SurfacePoint> hit = front(picker, p.x() + s * dx, p.y() + s * dy, depthTolerance);
                if (hit.isPresent()) {
                    out.put(p.name(), hit.get());
                    break;
                }
            }
        }
        return out;
    }

    private static Optional<SurfacePoint> front(Picker picker, double x, double y, double tol) {
        int n = 2 * RADIUS_PX + 1;
        Pick[] picks = new Pick[n * n];
        double front = Double.POSITIVE_INFINITY;
        for (int j = -RADIUS_PX; j <= RADIUS_PX; j++) {
            for (int i = -RADIUS_PX; i <= RADIUS_PX; i++) {
                if (i * i + j * j > RADIUS_PX * RADIUS_PX) continue;
                Pick pk = picker.pick(x + i, y + j).orElse(null);
                picks[(j + RADIUS_PX) * n + i + RADIUS_PX] = pk;
                if (pk != null) front = Math.min(front, pk.depth());
            }
        }
        Pick best = null;
        double bestD = Double.POSITIVE_INFINITY;
        for (int j = -RADIUS_PX; j <= RADIUS_PX; j++) {
            for (int i = -RADIUS_PX; i <= RADIUS_PX; i++) {
                Pick pk = picks[(j + RADIUS_PX) * n + i + RADIUS_PX];
                if (pk == null || pk.depth() > front + tol || i * i + j * j >= bestD) continue;
                best = pk;
                bestD = i * i + j * j;
            }
        }
        return Optional.ofNullable(best).map(Pick::point);
    }
}
