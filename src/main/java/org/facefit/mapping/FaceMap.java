package org.facefit.mapping;

import java.util.Arrays;
import java.util.concurrent.CompletableFuture;
import java.util.function.Supplier;
import org.facefit.correspond.TexturePoint;
import org.facefit.mapping.MappingSession.Stage;
import org.facefit.mapping.MappingSession.Variant;
import org.facefit.mesh.Mesh;
import org.facefit.param.BarycentricMapper;
import org.facefit.param.BoundaryMapping;
import org.facefit.param.ContourInterpolation;
import org.facefit.param.DirectMapper;
import org.facefit.param.Parameterizer;
import org.facefit.param.RestOfHead;
import org.facefit.param.WeightKind;
import org.facefit.project.Project;

/**
 * The linear texture map of the FaceFit paper (§4.3) and its precomputed stages, for one
 * {@link FaceLayout}: the Floater flattening of the face region with its border on a circle
 * ({@link Parameterizer}), the linear map {@code UV = M·T} from the controls' texture points
 * ({@link BarycentricMapper}, or {@link DirectMapper} for {@link Variant#DIRECT}), the interior
 * point constraints' correction ({@link InteriorConstraints}) and the extension to the rest of the
 * head ({@link RestOfHead}, continuous with the face border's UVs).
 *
 * <p>Calling order: {@link #precompute} (flatten, factor M, factor the rest of the head), then
 * {@link #remap} (face UVs, optionally the rest of the head) and {@link #moveTexturePoint} (rank-one
 * updates). The template drag ({@link TemplateDrag}) updates the flattening and rows of M in place.
 *
 * <p>Data: {@link #controls} #controls by 2 UVs ({@code u = x/width, v = 1 − y/height});
 * {@link #flatUV} and {@link #uv} #V by 2. {@link #restPending}: the rest of the head is behind the
 * face border (a border texture point moved) until {@link #extendPendingRest}.
 */
final class FaceMap {
    private final Mesh mesh;
    private final int width, height;
    private final StageClock clock;
    /** The linear map: face M·T, rest of the head. */
    final double[] uv;
    FaceLayout layout;
    Variant variant;
    Parameterizer.OrderingKind ordering;
    WeightKind weightKind = WeightKind.MEAN_VALUE;
    Parameterizer flattener;
    double[] flatUV;
    /** The outer border's flat positions (on the circle). */
    double[] circle;
    ContourInterpolation interpolation;
    /** The barycentric map, or null for the direct variant. */
    BarycentricMapper mapper;
    /** The direct map, or null for the barycentric variant. */
    DirectMapper direct;
    /** Null without interior constraints. */
    InteriorConstraints interior;
    RestOfHead rest;
    /** Flat positions each row of M was computed at. */
    double[] rowFlat;
    double[] controls = new double[0];
    boolean restPending;
    /** The flattening's elimination order of the free region vertices (last precompute), or null before it. */
    private volatile int[] vertexOrder;
    /** Whether {@link #precompute} runs the independent factorizations on their own threads (off: one after the other). */
    boolean concurrent = true;

    FaceMap(Mesh mesh, int width, int height, StageClock clock) {
        this.mesh = mesh;
        this.width = width;
        this.height = height;
        this.clock = clock;
        this.uv = new double[2 * mesh.vertexCount()];
    }

    /**
     * Flattens, builds M and factors the rest of the head. The three factorizations are independent
     * (each reads the mesh and the region only): the interior constraints and the rest of the head
     * run on their own threads ({@link StageJob}) while this thread flattens and builds M, so the
     * second core is busy where a stage alone leaves it idle (orderings, the supernodal LU's top
     * fronts, the solves). The interior constraints' system (the region minus its contours, a
     * subgraph of the flattening's) takes the flattening's elimination order, handed over as soon as
     * it is known, instead of a nested dissection of its own. Same arithmetic as one after the other,
     * so the same results bit for bit; failures surface in the same order (flattening, interior constraints, rest of the head).
     * Timings: FLATTEN and LINEAR_MAP are this thread's spans (LINEAR_MAP includes waiting for the
     * interior constraints), EXTENSION_FACTOR the rest-of-head job's own duration, overlapped with them.
     */
    void precompute(FaceLayout layout, Project project, Variant variant, Parameterizer.OrderingKind ordering) {
        this.layout = layout;
        this.variant = variant;
        this.ordering = ordering;
        long t2 = System.nanoTime();
        weightKind = WeightKind.ofProjectName(project.mapping().parameterization());
        WeightKind kind = weightKind;
        vertexOrder = null;
        CompletableFuture<int[]> flatOrder = new CompletableFuture<>();
        StageJob<InteriorConstraints> interiorJob = layout.interiorPoints.isEmpty() ? null
                : StageJob.start("interior-constraints", () -> newInteriorConstraints(layout, kind, ordering, flatOrder::join),
                        concurrent);
        StageJob<RestOfHead> restJob = StageJob.start("rest-of-head", () -> RestOfHead.precompute(mesh, layout.region, ordering),
                concurrent);
        long t3;
        try {
            flattener = new Parameterizer(ordering).weights(weightKind).orderingListener(o -> {
                vertexOrder = o;
                flatOrder.complete(o);
            });
            flattener.precompute(mesh.positions(), layout.flatteningRegion(mesh), layout.outer);
            controls = new double[2 * layout.controlIds.length];
            readControls(project);
            circle = borderPositions();
            flatUV = new double[2 * mesh.vertexCount()];
            flattener.solve(circle, flatUV);
            interpolation = ContourInterpolation.chordLength(mesh.positions(), layout.polygons, layout.featureIndexLists());
            t3 = System.nanoTime();
            clock.time(Stage.FLATTEN, t2, t3);

            mapper = null;
            direct = null;
            if (variant == Variant.BARYCENTRIC) {
                mapper = BarycentricMapper.precompute(flatUV, layout.region, layout.polygons, interpolation);
            } else {
                direct = DirectMapper.precompute(mesh.positions(), layout.region, layout.polygons, interpolation, ordering,
                        weightKind);
            }
            rowFlat = flatUV.clone();
        } finally {
            // no job outlives the precompute that started it; an earlier failure is the one thrown;
            // without the flattening's order (it failed first) the interior constraints order their own system
            flatOrder.complete(null);
            if (interiorJob != null) interiorJob.await();
            restJob.await();
        }
        interior = interiorJob == null ? null : interiorJob.join();
        clock.timeSince(Stage.LINEAR_MAP, t3);
        rest = restJob.join();
        clock.time(Stage.EXTENSION_FACTOR, 0, restJob.nanos());
    }

    /** The interior constraints' bumps for the current positions (ordered by the flattening's order of the last precompute). */
    InteriorConstraints newInteriorConstraints() {
        int[] order = vertexOrder;
        return newInteriorConstraints(layout, weightKind, ordering, () -> order);
    }

    private InteriorConstraints newInteriorConstraints(FaceLayout l, WeightKind kind, Parameterizer.OrderingKind o,
                                                       Supplier<int[]> order) {
        return InteriorConstraints.precompute(mesh.positions(), l.region, l.contourLoops, l.interiorPoints, kind, o, order);
    }

    /** The outer border on a circle of radius ½ about (½, ½), by chord length (convex: Floater's embedding condition). */
    double[] borderPositions() {
        return BoundaryMapping.toCircle(mesh.positions(), layout.outer, 0.5, 0.5, 0.5);
    }

    private void readControls(Project project) {
        int[] ids = layout.controlIds;
        for (int k = 0; k < ids.length; k++) {
            TexturePoint tp = project.correspondences().byId(ids[k]).texture();
            controls[2 * k] = tp.u(width);
            controls[2 * k + 1] = tp.v(height);
        }
    }

    /** The face UVs from all controls: UV₀ = M·T of the contour controls, plus the interior constraints' correction. */
    void mapFace() {
        int n = layout.contourControlCount;
        double[] contourControls = interior == null ? controls : Arrays.copyOf(controls, 2 * n);
        if (mapper != null) mapper.map(contourControls, uv);
        else direct.map(contourControls, uv);
        if (interior != null) interior.apply(controls, n, uv);
    }

    /**
     * Maps the face (timed as {@code stage}) and, when {@code extendRest}, the rest of the head
     * (timed as {@link Stage#EXTEND}; then not pending).
     */
    void remap(Stage stage, boolean extendRest) {
        long t0 = System.nanoTime();
        mapFace();
        long t1 = System.nanoTime();
        clock.time(stage, t0, t1);
        if (rest != null && extendRest) {
            rest.solve(uv);
            restPending = false;
        }
        clock.timeSince(Stage.EXTEND, t1);
    }

    /** Extends the rest of the head when it is pending. */
    void extendPendingRest() {
        if (restPending && rest != null) {
            rest.solve(uv);
            restPending = false;
        }
    }

    /**
     * Moves the controls of correspondence {@code id} to texture pixel (x, y) and updates the face
     * UVs: rank one ({@code M[:,k]·Δ} for a contour control and its effect on the interior correction,
     * {@code K[:,c]·Δ} for an interior one) when {@code mapped} and barycentric, else by a full M·T.
     * The rest of the head is extended at once when not {@code mapped}; otherwise it is marked pending
     * when it depends on the move — the border's UVs depend only on the border's feature points, and
     * the rest of the head only on the border's UVs; without contour interpolation the border's chain
     * vertices depend on every control.
     *
     * @return false when {@code id} drives no control (nothing changed)
     */
    boolean moveTexturePoint(int id, double x, double y, boolean mapped) {
        int[] ids = layout.controlIds;
        int n = layout.contourControlCount;
        boolean any = false;
        for (int k = 0; k < ids.length; k++) {
            if (ids[k] != id) continue;
            double u = x / width, v = 1 - y / height;
            if (mapper != null && mapped) {
                if (k < n) {
                    mapper.moveControl(k, u, v, uv);
                    if (interior != null) interior.contourControlMoved(mapper, k, u - controls[2 * k], v - controls[2 * k + 1], uv);
                } else {
                    interior.targetMoved(k - n, u - controls[2 * k], v - controls[2 * k + 1], uv);
                }
            }
            controls[2 * k] = u;
            controls[2 * k + 1] = v;
            any = true;
        }
        if (!any) return false;
        boolean onBorder = false;
        for (int k = 0; k < layout.borderControlCount(); k++) onBorder |= ids[k] == id;
        if (mapper == null || !mapped) mapFace();
        if (rest != null && !mapped) rest.solve(uv);
        else if (rest != null && (onBorder || !layout.interpolateContours)) restPending = true;
        return true;
    }

    /** Texture contour point (pixels) of a contour vertex, by the arc-length interpolation (§4.3). */
    double[] texturePointOfVertex(int v) {
        int base = 0;
        for (MappedContour cd : layout.contours) {
            int[] vs = cd.path().vertices();
            for (int k = 0; k < vs.length; k++) {
                if (vs[k] != v) continue;
                int a = base + cd.texture().featureA(k), b = base + cd.texture().featureB(k);
                double wb = cd.texture().weightB(k);
                double u = (1 - wb) * controls[2 * a] + wb * controls[2 * b];
                double vv = (1 - wb) * controls[2 * a + 1] + wb * controls[2 * b + 1];
                return new double[] {u * width, (1 - vv) * height};
            }
            base += cd.contour().ids().size();
        }
        throw new IllegalArgumentException("vertex " + v + " is on no contour");
    }

    /**
     * The texture point (pixels) of a vertex: on a mapped contour its contour point
     * ({@link #texturePointOfVertex}), elsewhere (the lips' outline, whose feature points are interior
     * constraints) where the current map puts it.
     */
    double[] texturePointOrMapped(int v) {
        for (MappedContour cd : layout.contours) for (int u : cd.path().vertices()) if (u == v) return texturePointOfVertex(v);
        return new double[] {uv[2 * v] * width, (1 - uv[2 * v + 1]) * height};
    }
}
