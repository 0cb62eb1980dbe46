package org.facefit.render;

import boofcv.struct.image.InterleavedU8;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;
import org.joml.Vector3f;
import org.facefit.mesh.MeshTopology;
import org.facefit.correspond.SurfacePoint;
import org.facefit.landmarks.MeshPointFinder;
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
    private final Bounds bounds;
    private final int[] rimVertices;
    private final double[] rimXy;
    /** How far (pixels of the render) a lid or lip point may be from an opening's rim to snap to it. */
    public static final double RIM_SNAP_PX = 6;
    /** Fraction of the mesh's size a hit may lie behind the front-most hit near a point. */
    public static final double DEPTH_TOLERANCE = 0.02;

    private FrontView(Mesh mesh, Camera camera, int width, int height, InterleavedU8 image) {
        this.mesh = mesh;
        this.camera = camera;
        this.width = width;
        this.height = height;
        this.image = image;
        this.bvh = RayMeshIntersector.precompute(mesh);
        this.bounds = Bounds.of(mesh);
        List<int[]> loops = new ArrayList<>(MeshTopology.of(mesh).boundaryLoops());
        loops.sort(Comparator.comparingInt(l -> -l.length));
        List<Integer> rims = new ArrayList<>();
        for (int k = 1; k < loops.size(); k++) for (int v : loops.get(k)) rims.add(v);
        rimVertices = rims.stream().mapToInt(Integer::intValue).toArray();
        rimXy = new double[2 * rimVertices.length];
        Vector3f q = new Vector3f();
        for (int i = 0; i < rimVertices.length; i++) {
            int v = rimVertices[i];
            camera.project(mesh.x(v), mesh.y(v), mesh.z(v), width, height, q);
            rimXy[2 * i] = q.x;
            rimXy[2 * i + 1] = q.y;
        }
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

    /** Depth tolerance for {@link MeshPointFinder}: {@link #DEPTH_TOLERANCE} of the mesh's bounding-box diagonal. */
    public double depthTolerance() {
        double x = bounds.sizeX(), y = bounds.sizeY(), z = bounds.sizeZ();
        return DEPTH_TOLERANCE * Math.sqrt(x * x + y * y + z * z);
    }
    public Mesh mesh() { return mesh; }

    /**
     * The vertex on an opening's rim (every boundary loop but the longest, the neck cut) whose image
     * is nearest (x, y), within {@link #RIM_SNAP_PX} pixels.
     */
    public Optional<SurfacePoint> rim(double x, double y) {
        int best = -1;
        double bestD = RIM_SNAP_PX * RIM_SNAP_PX;
        for (int i = 0; i < rimVertices.length; i++) {
            double dx = rimXy[2 * i] - x, dy = rimXy[2 * i + 1] - y, d = dx * dx + dy * dy;
            if (d < bestD) {
                bestD = d;
                best = rimVertices[i];
            }
        }
        return best < 0 ? Optional.empty() : Optional.of(SurfacePoint.ofVertex(best));
    }

    /** The surface point under image position (x, y) (pixels, y down, origin top-left corner), if the ray hits. */
    public Optional<MeshPointFinder.Pick> pick(double x, double y) {
        Ray r = camera.unproject(x, y, width, height);
        RayMeshIntersector.Hit hit = bvh.closestHit(r.origin().x(), r.origin().y(), r.origin().z(),
                r.direction().x(), r.direction().y(), r.direction().z());
        if (hit == null) return Optional.empty();
        SurfacePoint p = SurfacePoint.onTriangle(hit.triangle(), hit.w(), hit.u(), hit.v());
        return Optional.of(new MeshPointFinder.Pick(p, hit.distance()));
    }
}
