package org.facefit.ui.edit;

import org.facefit.correspond.SurfacePoint;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.RayMeshIntersector;
import org.facefit.render.Ray;

/**
 * Picks surface points under the mouse: the ray through the pixel ({@code Camera.unproject}) against
 * the mesh's bounding-volume hierarchy ({@link RayMeshIntersector}), refitted when the mesh has moved.
 * With snapping on, the hit becomes the nearest corner of the hit triangle.
 */
public final class MeshPicker {
    private Mesh mesh;
    private RayMeshIntersector bvh;
    private boolean snap;

    public boolean snapping() { return snap; }
    public void setSnapping(boolean on) { snap = on; }

    /** The surface point under window pixel (x, y), or null if the ray misses. */
    public SurfacePoint pick(Mesh m, ViewPort view, double x, double y) {
        RayMeshIntersector.Hit hit = hit(m, view, x, y);
        if (hit == null) return null;
        SurfacePoint p = SurfacePoint.onTriangle(hit.triangle(), hit.w(), hit.u(), hit.v());
        return snap ? SurfacePoint.ofVertex(p.nearestVertex(m)) : p;
    }

    public RayMeshIntersector.Hit hit(Mesh m, ViewPort view, double x, double y) {
        if (m == null) return null;
        if (m != mesh) {
            mesh = m;
            bvh = RayMeshIntersector.precompute(m);
        } else if (bvh.isStale()) {
            bvh.refit();
        }
        Ray r = view.ray(x, y);
        return bvh.closestHit(r.origin().x(), r.origin().y(), r.origin().z(), r.direction().x(), r.direction().y(), r.direction().z());
    }
}
