package org.facefit.mapping;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.facefit.correspond.ContourPath;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TextureContour;
import org.facefit.mapping.MappingSession.Stage;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.param.ContourInterpolation;
import org.facefit.param.HoleTriangulation;
import org.facefit.param.MeshRegion;
import org.facefit.project.Project;

/**
 * What of a project drives the mapping (FaceFit paper §4.3), the first precompute stage: the mesh
 * contours of the region border ({@code mapping.region}) and of the other closed contours that bound
 * the face region as holes (eyes, mouth), the region itself ({@link MeshRegion#floodFill}), and the
 * controls — the contours' feature points first, then the interior point constraints
 * ({@link InteriorConstraints}); correspondences that do neither are ignored.
 *
 * <p>Immutable once built; a new layout is built at every precompute. Loops are arrays of mesh
 * vertex ids; {@link #contourLoops} are the full mesh contours, {@link #polygons} the loops the
 * linear map interpolates (the coarse feature polygons when {@code mapping.interpolateContours} is off).
 */
final class FaceLayout {
    /** The region border first, then the closed contours bounding the region. */
    final List<MappedContour> contours;
    /** The region border's vertices. */
    final int[] outer;
    final MeshRegion region;
    /** The full mesh contour loops, border first. */
    final List<int[]> contourLoops;
    /** The loops the linear map interpolates. */
    final List<int[]> polygons;
    /** Whether chain vertices between feature points are interpolated on the texture. */
    final boolean interpolateContours;
    /** Correspondence id of each control. */
    final int[] controlIds;
    /** Mesh vertex of each control. */
    final int[] controlVertex;
    /** Controls {@code [0, n)} are on contours, {@code [n, #controls)} interior constraints. */
    final int contourControlCount;
    final List<InteriorConstraints.Point> interiorPoints;
    /** Ids of correspondences that do not drive the mapping. */
    final List<Integer> ignored;

    private FaceLayout(List<MappedContour> contours, MeshRegion region, List<int[]> polygons, boolean interpolate,
            int[] controlIds, int[] controlVertex, int contourControlCount, List<InteriorConstraints.Point> interior,
            List<Integer> ignored) {
        this.contours = List.copyOf(contours);
        this.outer = contours.get(0).path().vertices();
        this.region = region;
        List<int[]> loops = new ArrayList<>();
        for (MappedContour cd : contours) loops.add(cd.path().vertices());
        this.contourLoops = loops;
        this.polygons = polygons;
        this.interpolateContours = interpolate;
        this.controlIds = controlIds;
        this.controlVertex = controlVertex;
        this.contourControlCount = contourControlCount;
        this.interiorPoints = List.copyOf(interior);
        this.ignored = List.copyOf(ignored);
    }

    /**
     * Builds the layout of a project on a mesh; times {@link Stage#CONTOURS} and {@link Stage#REGION}.
     *
     * @throws IllegalArgumentException (one line) when the project cannot be mapped: no region contour,
     *                                  unknown vertex, contours not connected on the mesh, …
     */
    static FaceLayout build(Project project, Mesh mesh, MeshTopology topo, StageClock clock) {
        long t0 = System.nanoTime();
        FeatureContour.Name regionName = project.mapping().region();
        FeatureContour border = project.contour(regionName).orElseThrow(() -> new IllegalArgumentException(
                "the project has no " + regionName + " contour (the mapped region's border)"));
        if (!border.closed()) throw new IllegalArgumentException("the region contour " + regionName + " must be closed");
        for (Correspondence c : project.correspondences().all()) {
            if (!c.mesh().isValidFor(mesh)) {
                throw new IllegalArgumentException("correspondence " + c.id() + ": mesh point " + c.mesh()
                        + " is not on this mesh (" + mesh.vertexCount() + " vertices, " + mesh.triangleCount() + " triangles)");
            }
        }
        List<MappedContour> contours = new ArrayList<>();
        contours.add(contourData(project, mesh, topo, border));
        for (FeatureContour fc : project.contours()) {
            if (fc.name() == regionName || !fc.closed() || fc.isOutline()) continue;
            contours.add(contourData(project, mesh, topo, fc));
        }
        long t1 = System.nanoTime();
        clock.time(Stage.CONTOURS, t0, t1);

        int[] outer = contours.get(0).path().vertices();
        List<int[]> loops = new ArrayList<>();
        for (MappedContour cd : contours) loops.add(cd.path().vertices());
        MeshRegion region = MeshRegion.floodFill(mesh, topo, loops, seedTriangle(mesh, outer, loops));
        // a contour outside the face is not a hole: keep only contours bounding the region
        List<MappedContour> kept = new ArrayList<>();
        for (MappedContour cd : contours) {
            boolean in = true;
            for (int v : cd.path().vertices()) in &= region.contains(v);
            if (in) kept.add(cd);
        }
        if (kept.isEmpty() || kept.get(0) != contours.get(0)) {
            throw new IllegalArgumentException("the " + regionName + " contour does not bound the region found inside it");
        }
        List<int[]> polygons = new ArrayList<>();
        List<int[]> controlsOnLoops = new ArrayList<>();
        List<Integer> ids = new ArrayList<>();
        for (MappedContour cd : kept) {
            polygons.add(cd.path().vertices());
            controlsOnLoops.add(cd.path().featureIndices());
            ids.addAll(cd.contour().ids());
        }
        int contourControlCount = ids.size();
        List<InteriorConstraints.Point> interior = interiorCandidates(project, mesh, region, ids, polygons);
        for (InteriorConstraints.Point ip : interior) ids.add(ip.id());
        int[] controlIds = ids.stream().mapToInt(Integer::intValue).toArray();
        int[] controlVertex = new int[controlIds.length];
        for (int k = 0; k < controlIds.length; k++) {
            controlVertex[k] = project.correspondences().byId(controlIds[k]).mesh().nearestVertex(mesh);
        }
        List<Integer> ignored = new ArrayList<>();
        for (Correspondence c : project.correspondences().all()) if (!ids.contains(c.id())) ignored.add(c.id());
        boolean interpolate = project.mapping().interpolateContours();
        // without interpolation only the feature points are constrained: the map sees the coarse polygons
        List<int[]> mapped = interpolate ? polygons : ContourInterpolation.featurePolygons(polygons, controlsOnLoops);
        FaceLayout layout = new FaceLayout(kept, region, mapped, interpolate, controlIds, controlVertex,
                contourControlCount, interior, ignored);
        clock.timeSince(Stage.REGION, t1);
        return layout;
    }

    /** Per polygon, the indices of its vertices that carry a control (every vertex without interpolation). */
    List<int[]> featureIndexLists() {
        if (!interpolateContours) return ContourInterpolation.everyVertex(polygons);
        List<int[]> out = new ArrayList<>();
        for (MappedContour cd : contours) out.add(cd.path().featureIndices());
        return out;
    }

    /** Correspondence ids of the interior point constraints, in control order. */
    List<Integer> interiorIds() {
        List<Integer> out = new ArrayList<>();
        for (InteriorConstraints.Point p : interiorPoints) out.add(p.id());
        return out;
    }

    /** Mesh vertices the interior constraints pin (a vertex point's vertex, a triangle point's corners off contours), sorted. */
    int[] interiorVertices() {
        return interiorPoints.stream().flatMapToInt(p -> Arrays.stream(p.own())).sorted().distinct().toArray();
    }

    /** Controls on the region border: the first this many. */
    int borderControlCount() { return contours.get(0).contour().ids().size(); }

    /**
     * The region for the flattening: the face region with its holes (the inner contours: mouth,
     * eyes) closed by a triangulation of each contour ({@link HoleTriangulation}), so that the only
     * boundary is the pinned outer border and the flattened holes keep their 3D corner angles (a fan
     * to a virtual centroid vertex opens sharp mouth corners, and mapping those onto the texture's
     * sharp corners folds the corner fans). A hole whose loop is not a simple polygon in its plane
     * stays open (closed by the Parameterizer's fan).
     */
    MeshRegion flatteningRegion(Mesh mesh) {
        int[] rt = region.triangles();
        int[] ids = region.triangleIds();
        List<int[]> fill = new ArrayList<>();
        int extra = 0;
        for (int l = 1; l < contourLoops.size(); l++) {
            int[] loop = contourLoops.get(l);
            if (!runsWithRegion(rt, loop[0], loop[1])) loop = reversed(loop);
            int[] t;
            try {
                t = HoleTriangulation.fill(mesh.positions(), loop);
            } catch (IllegalArgumentException notSimple) {
                // a contour with few feature points may cut across its opening: leave that hole open
                continue;
            }
            fill.add(t);
            extra += t.length;
        }
        if (extra == 0) return region;
        int[] tris = Arrays.copyOf(mesh.triangles(), mesh.triangles().length + extra);
        int w = mesh.triangles().length;
        for (int[] t : fill) {
            System.arraycopy(t, 0, tris, w, t.length);
            w += t.length;
        }
        Mesh closed = Mesh.of(mesh.positions().clone(), tris);
        int[] allIds = Arrays.copyOf(ids, ids.length + extra / 3);
        for (int k = 0; k < extra / 3; k++) allIds[ids.length + k] = mesh.triangleCount() + k;
        return MeshRegion.of(closed, allIds);
    }

    /** Whether a region triangle has the directed edge a→b. */
    private static boolean runsWithRegion(int[] tris, int a, int b) {
        for (int t = 0; t < tris.length; t += 3) {
            for (int j = 0; j < 3; j++) if (tris[t + j] == a && tris[t + (j + 1) % 3] == b) return true;
        }
        return false;
    }

    private static int[] reversed(int[] a) {
        int[] r = new int[a.length];
        for (int i = 0; i < a.length; i++) r[i] = a[a.length - 1 - i];
        return r;
    }

    private static MappedContour contourData(Project project, Mesh mesh, MeshTopology topo, FeatureContour fc) {
        ContourPath path;
        try {
            path = ContourPath.of(mesh, topo, fc, project.correspondences());
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("contour " + fc.name() + ": " + e.getMessage(), e);
        }
        return new MappedContour(fc, path, TextureContour.of(path));
    }

    /**
     * A triangle inside the border and outside the inner contours: the one whose centroid lies
     * farthest out of the face (+z) and nearest the border's centroid, among those touching no contour.
     */
    private static int seedTriangle(Mesh mesh, int[] border, List<int[]> loops) {
        boolean[] onContour = new boolean[mesh.vertexCount()];
        for (int[] l : loops) for (int v : l) onContour[v] = true;
        double cx = 0, cy = 0, cz = 0;
        for (int v : border) {
            cx += mesh.x(v);
            cy += mesh.y(v);
            cz += mesh.z(v);
        }
        cx /= border.length;
        cy /= border.length;
        cz /= border.length;
        int best = -1;
        double bestScore = Double.NEGATIVE_INFINITY;
        int[] tris = mesh.triangles();
        for (int t = 0; t < mesh.triangleCount(); t++) {
            int a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
            if (onContour[a] || onContour[b] || onContour[c]) continue;
            double x = (mesh.x(a) + mesh.x(b) + mesh.x(c)) / 3;
            double y = (mesh.y(a) + mesh.y(b) + mesh.y(c)) / 3;
            double z = (mesh.z(a) + mesh.z(b) + mesh.z(c)) / 3;
            double score = (z - cz) - Math.hypot(x - cx, y - cy);
            if (score > bestScore) {
                bestScore = score;
                best = t;
            }
        }
        if (best < 0) throw new IllegalArgumentException("no triangle inside the region contour");
        return best;
    }

    /**
     * Correspondences that are no contour control: those inside the region (on no contour) become
     * interior constraints ({@link InteriorConstraints}), the others are ignored.
     */
    private static List<InteriorConstraints.Point> interiorCandidates(Project project, Mesh mesh, MeshRegion region,
            List<Integer> contourIds, List<int[]> loops) {
        boolean[] onContour = new boolean[mesh.vertexCount()];
        for (int[] l : loops) for (int v : l) onContour[v] = true;
        List<Integer> cand = new ArrayList<>();
        List<SurfacePoint> pts = new ArrayList<>();
        for (Correspondence c : project.correspondences().all()) {
            if (contourIds.contains(c.id())) continue;
            cand.add(c.id());
            pts.add(c.mesh());
        }
        int[] ids = cand.stream().mapToInt(Integer::intValue).toArray();
        return InteriorConstraints.select(mesh, region, onContour, ids, pts);
    }
}
