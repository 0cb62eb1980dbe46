package org.facefit.ui.edit;

import java.util.List;

import org.facefit.correspond.Correspondence;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.mesh.RayMeshIntersector;
import org.facefit.template.FeatureTemplate;
import org.joml.Vector3f;
import org.joml.Vector3fc;

/**
 * The editor's hit tests: which correspondence's mesh end (visible, not behind the head) or texture
 * end lies under a click, and which template curve passes nearest. Radii in
 * {@link EditController#POINT_PICK_RADIUS} and {@link EditController#CURVE_PICK_RADIUS}.
 */
final class EditPicking {
    /** A point counts as hidden when the surface in front is nearer than this fraction of its distance. */
    static final double OCCLUSION_SLACK = 0.01;

    private final EditModel model;
    private final ViewPort view;
    private final MeshPicker picker;
    private double texturePickRadius = EditController.POINT_PICK_RADIUS;

    EditPicking(EditModel model, ViewPort view, MeshPicker picker) {
        this.model = model;
        this.view = view;
        this.picker = picker;
    }

    double texturePickRadius() { return texturePickRadius; }
    void setTexturePickRadius(double r) { texturePickRadius = r; }

    /** The id of the correspondence whose mesh end projects within the point radius of (x, y), nearest first; -1 if none. */
    int meshPointAt(double x, double y) {
        int best = -1;
        double bestD = EditController.POINT_PICK_RADIUS;
        double[] p = new double[3];
        for (Correspondence c : model.correspondences().all()) {
            c.mesh().position(model.mesh(), p);
            Vector3f s = view.project(p[0], p[1], p[2]);
            double d = Math.hypot(s.x - x, s.y - y);
            if (s.z >= 0 && s.z <= 1 && d <= bestD && !occluded(p)) {
                bestD = d;
                best = c.id();
            }
        }
        return best;
    }

    /** A surface point hidden by the surface in front of it (a point on the back of the head). */
    private boolean occluded(double[] p) {
        Vector3f s = view.project(p[0], p[1], p[2]);
        RayMeshIntersector.Hit hit = picker.hit(model.mesh(), view, s.x, s.y);
        if (hit == null) return false;
        // Ray origins are on the near plane (JOML unprojectRay): measure from there.
        Vector3fc o = view.ray(s.x, s.y).origin();
        double own = Math.sqrt((p[0] - o.x()) * (p[0] - o.x()) + (p[1] - o.y()) * (p[1] - o.y()) + (p[2] - o.z()) * (p[2] - o.z()));
        return hit.distance() < own - OCCLUSION_SLACK * own;
    }

    /** The id of the correspondence whose texture end is within {@link #texturePickRadius()} of (tx, ty); -1 if none. */
    int texturePointAt(double tx, double ty) {
        int best = -1;
        double bestD = texturePickRadius;
        for (Correspondence c : model.correspondences().all()) {
            double d = Math.hypot(c.texture().x() - tx, c.texture().y() - ty);
            if (d <= bestD) {
                bestD = d;
                best = c.id();
            }
        }
        return best;
    }

    /** The template curve whose projected polyline passes nearest (x, y), within the curve radius; null if none. */
    EditController.CurveHit curveAt(double x, double y) {
        EditController.CurveHit best = null;
        for (String t : model.templateNames()) {
            FeatureTemplate tpl = model.template(t);
            List<String> names = tpl.curveNames();
            List<ParabolicCurve3D> curves = tpl.curves();
            for (int i = 0; i < curves.size(); i++) {
                double d = screenDistance(curves.get(i).sampleByArcLength(EditController.CURVE_SAMPLES), x, y);
                if (d <= EditController.CURVE_PICK_RADIUS && (best == null || d < best.distancePixels())) {
                    best = new EditController.CurveHit(t, names.get(i), d);
                }
            }
        }
        return best;
    }

    /** Screen distance from (x, y) to the projection of a polyline (#P by 3, flat). */
    double screenDistance(double[] xyz, double x, double y) {
        double best = Double.POSITIVE_INFINITY;
        Vector3f prev = null;
        for (int i = 0; i < xyz.length; i += 3) {
            Vector3f s = view.project(xyz[i], xyz[i + 1], xyz[i + 2]);
            if (prev != null) best = Math.min(best, segmentDistance(x, y, prev.x, prev.y, s.x, s.y));
            prev = s;
        }
        return best;
    }

    static double segmentDistance(double px, double py, double ax, double ay, double bx, double by) {
        double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
        double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2));
        return Math.hypot(px - (ax + t * dx), py - (ay + t * dy));
    }
}
