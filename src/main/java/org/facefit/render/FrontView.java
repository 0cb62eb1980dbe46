package org.facefit.render;

import boofcv.struct.image.InterleavedU8;
import java.util.Optional;
import org.facefit.correspond.SurfacePoint;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.RayMeshIntersector;

/**
 * A head seen from the front (+z), shaded, offscreen, with the picker that takes a pixel of that
 * image back to the surface point under it: what finds feature points on a mesh from a detector
 * that sees only images.
 */
public final class FrontView {
    private final Mesh mesh;
    private final Camera camera;
    private final int width, height;
    private final InterleavedU8 image;
    private final RayMeshIntersector bvh;

    private FrontView(Mesh mesh, Camera camera, int width, int height, InterleavedU8 image) {
        this.mesh = mesh;
        this.camera = camera;
        this.width = width;
        this.height = height;
        this.image = image;
        this.bvh = RayMeshIntersector.precompute(mesh);
    }

    /**
     * Renders the mesh from the front into a {@code size} × {@code size} image (OpenGL on OSMesa).
     *
     * @throws GlUnavailableException when there is no OpenGL
     */
    public static FrontView render(Mesh mesh, int size) {
        Camera cam = new Camera().preset(Camera.Preset.FRONT).fit(Bounds.of(mesh), size, size);
        InterleavedU8 img = OffscreenRenderer.render(mesh, null, cam, SceneRenderer.Mode.SHADED, false, size, size);
        return new FrontView(mesh, cam, size, size, img);
    }

    public InterleavedU8 image() { return image; }
    public Mesh mesh() { return mesh; }

    /** The surface point under image position (x, y) (pixels, y down, origin top-left corner), if the ray hits. */
    public Optional<SurfacePoint> pick(double x, double y) {
        Ray r = camera.unproject(x, y, width, height);
        RayMeshIntersector.Hit hit = bvh.closestHit(r.origin().x(), r.origin().y(), r.origin().z(),
                r.direction().x(), r.direction().y(), r.direction().z());
        if (hit == null) return Optional.empty();
        return Optional.of(SurfacePoint.onTriangle(hit.triangle(), hit.w(), hit.u(), hit.v()));
    }
}
