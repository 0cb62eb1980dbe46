package org.facefit.mapping;

import java.util.Arrays;
import java.util.List;
import org.facefit.mapping.MappingSession.Stage;
import org.facefit.mapping.MappingSession.Variant;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.param.BarycentricMapper;
import org.facefit.param.ContourInterpolation;
import org.facefit.param.DirectMapper;
import org.facefit.param.LocalReflattener;
import org.facefit.param.RestOfHead;

/**
 * The template drag of the FaceFit paper (§4.4): drag → template parameters → deformation →
 * re-parameterization → remap, on a {@link FaceMap}. A {@link #step} deforms the mesh by the
 * template's precomputed deformation and re-flattens either
 * <ul>
 * <li>a window around the template's region ({@link LocalReflattener} via {@link DragWindow},
 *     factored at the drag's first step or by {@link #prepare}) when the region stays inside the face
 *     and the variant is barycentric: the face border, the circle and the rest of the head stay put,
 *     only window rows of M whose vertex moved more than {@link #FLAT_TOLERANCE} (and the contour
 *     rows) are recomputed and only their UVs remapped; the state becomes {@link SessionState#DRAG_WINDOW};</li>
 * <li>or globally ({@code Parameterizer.updateGeometry}: iterative, the last factorization as
 *     preconditioner), with the rows of M that moved recomputed; the state becomes
 *     {@link SessionState#DRAG_GLOBAL}.</li>
 * </ul>
 * {@link #end} refactors, solves the flattening globally, rebuilds M exactly and untangles, so the
 * result equals a fresh session's. The linear map is shown during a drag.
 */
final class TemplateDrag {
    /** A drag step recomputes a row of M when its vertex moved more than this in the flattening (unit-diameter disc). */
    static final double FLAT_TOLERANCE = 1e-4;
    /**
     * Relative residual at which a windowed drag step stops iterating (LocalReflattener's default is
     * 1e-10): on the 13k / 51k heads (mouth drag, L +2 %) 1e-7 moves the drag-step UVs by 1e-6 /
     * 0.022 px at 512² against 1e-10 and halves the iterations (6–7 → 3); the end of the drag is exact.
     */
    static final double SOLVE_TOLERANCE = 1e-7;
    /**
     * Mean edge length (dm) of the mouth template's deformed region on the embedded head (0.0302 with
     * the default project): the resolution {@link LocalReflattener#DEFAULT_MARGIN} was measured at
     * (docs/benchmarks/reflatten.md).
     */
    static final double REFERENCE_EDGE = 0.030;
    /**
     * Margin of the drag window in head units: {@link LocalReflattener#DEFAULT_MARGIN} rings at the
     * embedded head's resolution. The ring count on the current mesh is this over the mean edge
     * length of the template's region, so a head subdivided k times gets about {@code 8 << k} rings.
     */
    static final double WINDOW_MARGIN_WIDTH = LocalReflattener.DEFAULT_MARGIN * REFERENCE_EDGE;

    private final Mesh mesh;
    private final MeshTopology topo;
    private final FaceMap map;
    private final ShownMap shown;
    private final StageClock clock;
    private final DragWindow window = new DragWindow();
    /** The dragged template's region touches no vertex of the rest of the head. */
    private boolean insideFace;
    private int lastRows;
    private boolean splitRows = true;
    private boolean[] onPolyCache;
    private List<int[]> onPolyFor;

    TemplateDrag(Mesh mesh, MeshTopology topo, FaceMap map, ShownMap shown, StageClock clock) {
        this.mesh = mesh;
        this.topo = topo;
        this.map = map;
        this.shown = shown;
        this.clock = clock;
    }

    /**
     * One drag step from state {@code before} (mapped or dragging): sets the template's parameters,
     * deforms the mesh, re-flattens and remaps (positions and UVs written).
     *
     * @return the state after the step: {@link SessionState#DRAG_WINDOW} or {@link SessionState#DRAG_GLOBAL}
     */
    SessionState step(TemplateSlot s, double[] params, SessionState before) {
        long t0 = System.nanoTime();
        s.live.setParameters(params);
        insideFace = s.insideFace;
        shown.untangle().invalidate();
        s.applier.apply(s.live);
        long t1 = System.nanoTime();
        clock.time(Stage.DEFORM, t0, t1);
        clock.fire(Stage.DEFORM);
        SessionState after = SessionState.DRAG_WINDOW;
        if (!reflattenLocally(s, t1, before.flatExact())) {
            reflattenAndRemap(t1, before.dragging());
            after = SessionState.DRAG_GLOBAL;
        }
        clock.timeSince(Stage.DRAG_STEP, t0);
        clock.fire(Stage.DRAG_STEP);
        return after;
    }

    /**
     * The windowed step.
     *
     * @return false when the global path must be taken (then nothing was changed)
     */
    private boolean reflattenLocally(TemplateSlot s, long t1, boolean flatExact) {
        if (!windowed(s) || window.failed(s)) return false;
        double[] p = mesh.positions();
        try {
            if (!window.has(s, map.flattener)) {
                if (!flatExact) return false; // a switch of template after a global step of the same drag
                build(s);
            }
            window.solve(p, map.circle, map.flatUV);
        } catch (IllegalArgumentException e) {
            // the deformer moved a vertex outside the window's moved set: global path for this drag
            window.fail(s);
            return false;
        }
        map.interpolation = ContourInterpolation.chordLength(p, map.layout.polygons, map.layout.featureIndexLists());
        long ts = System.nanoTime();
        clock.time(Stage.FLAT_SOLVE, t1, ts);
        int[] vertices = window.vertices();
        int[] rows = changedRows(vertices);
        // only the recomputed rows' UVs change; the face border and the rest of the head stay put
        map.mapper.updateRows(rows, map.flatUV, map.interpolation, map.uv, splitRows ? vertices : null);
        long t2 = System.nanoTime();
        clock.time(Stage.MAP_ROWS, ts, t2);
        clock.time(Stage.REFLATTEN, t1, t2);
        if (map.interior != null) {
            map.interior.rowsRemapped(rows, map.controls, map.layout.contourControlCount, map.uv);
        }
        shown.write();
        long t3 = System.nanoTime();
        clock.time(Stage.EXTEND, t3, t3);
        clock.timeSince(Stage.REMAP, t2);
        return true;
    }

    private boolean windowed(TemplateSlot s) {
        return map.variant == Variant.BARYCENTRIC && s.insideFace && map.mapper != null;
    }

    private void reflattenAndRemap(long t1, boolean dragging) {
        double[] p = mesh.positions();
        FaceLayout layout = map.layout;
        map.flattener.updateGeometry(p);
        map.interpolation = ContourInterpolation.chordLength(p, layout.polygons, layout.featureIndexLists());
        map.circle = map.borderPositions();
        map.flattener.solve(map.circle, map.flatUV);
        long ts = System.nanoTime();
        clock.time(Stage.FLAT_SOLVE, t1, ts);
        if (map.variant == Variant.BARYCENTRIC) {
            int[] rv = layout.region.vertices();
            int[] rows = new int[rv.length];
            int n = selectMovedRows(rv, rows);
            lastRows = n;
            map.mapper.updateRows(map.flatUV, layout.polygons, map.interpolation, Arrays.copyOf(rows, n));
        } else {
            map.direct = DirectMapper.precompute(p, layout.region, layout.polygons, map.interpolation, map.ordering,
                    map.weightKind);
        }
        if (map.rest != null && !insideFace) map.rest.updateGeometry(p);
        long t2 = System.nanoTime();
        clock.time(Stage.MAP_ROWS, ts, t2);
        clock.time(Stage.REFLATTEN, t1, t2);
        remap(dragging);
        clock.timeSince(Stage.REMAP, t2);
    }

    /** Remaps the face and, unless a drag inside the face is under way, the rest of the head; writes the UVs. */
    private void remap(boolean dragging) {
        map.remap(Stage.REMAP, !(insideFace && dragging));
        shown.write();
    }

    /**
     * Ends a drag in state {@code state} (dragging): refactors the flattening for the new geometry,
     * solves it globally when the drag used a window, rebuilds M exactly and the interior
     * constraints for the deformed mesh, and untangles. The window is kept for the next drag of the
     * same template. The interior constraints' factorization and the rest of the head's refactor
     * do not depend on the flattening: they run on their own threads ({@link StageJob}) while this
     * thread refactors the flattening and rebuilds M (same arithmetic, the same maps bit for bit).
     */
    void end(SessionState state) {
        long t0 = System.nanoTime();
        RestOfHead rest = map.rest;
        StageJob<InteriorConstraints> interiorJob = map.interior == null ? null
                : StageJob.start("interior-constraints", map::newInteriorConstraints, map.concurrent);
        StageJob<RestOfHead> restJob = rest == null ? null
                : StageJob.start("rest-of-head-commit", () -> { rest.commit(); return rest; }, map.concurrent);
        FaceLayout layout = map.layout;
        try {
            map.flattener.commit();
            if (!state.flatExact()) map.flattener.solve(map.circle, map.flatUV);
            window.clearFailure();
            if (map.mapper != null) {
                map.mapper = BarycentricMapper.precompute(map.flatUV, layout.region, layout.polygons, map.interpolation);
                map.rowFlat = map.flatUV.clone();
            }
        } finally {
            // failures surface in the order of the stages: flattening, rest of the head, interior constraints
            if (restJob != null) restJob.await();
            if (interiorJob != null) interiorJob.await();
        }
        if (restJob != null) restJob.join();
        if (interiorJob != null) map.interior = interiorJob.join();
        if (map.mapper != null || map.interior != null) remap(true);
        shown.untangleAndWrite();
        if (!layout.interpolateContours && map.rest != null && insideFace) {
            // the border's chain vertices moved with M: re-extend the rest of the head once
            map.rest.solve(map.uv);
            shown.write();
        }
        clock.timeSince(Stage.END_DRAG, t0);
        clock.fire(Stage.END_DRAG);
    }

    /** A precompute ended any drag under way: a template whose window failed may try one again. */
    void abandon() { window.clearFailure(); }

    /** Builds the window of a template ahead of its drag when it takes the windowed path and has none. */
    void prepare(TemplateSlot s, SessionState state) {
        if (!windowed(s) || !state.flatExact() || window.has(s, map.flattener)) return;
        try {
            build(s);
        } catch (IllegalArgumentException e) {
            window.drop();
        }
    }

    /** Builds and factors the drag window of a template (the "first step of a drag" cost). */
    private void build(TemplateSlot s) {
        window.build(s, map.flattener, s.applier.region().interior(), windowMargin(s), SOLVE_TOLERANCE);
    }

    /** Rings of the drag window: {@link #WINDOW_MARGIN_WIDTH} over the mean edge length of the template's region. */
    private int windowMargin(TemplateSlot s) {
        int[] vs = s.applier.region().vertices();
        double[] p = mesh.positions();
        double sum = 0;
        long n = 0;
        for (int v : vs) {
            for (int j = 0; j < topo.degree(v); j++) {
                int u = topo.neighbor(v, j);
                double dx = p[3 * u] - p[3 * v], dy = p[3 * u + 1] - p[3 * v + 1], dz = p[3 * u + 2] - p[3 * v + 2];
                sum += Math.sqrt(dx * dx + dy * dy + dz * dz);
                n++;
            }
        }
        if (n == 0 || sum == 0) return LocalReflattener.DEFAULT_MARGIN;
        return Math.max(1, (int) Math.round(WINDOW_MARGIN_WIDTH / (sum / n)));
    }

    /** Of {@code candidates}, the vertices that moved in the flattening since their row of M, plus the contour vertices. */
    private int[] changedRows(int[] candidates) {
        int[] rows = new int[candidates.length];
        int n = selectMovedRows(candidates, rows);
        // contour vertices outside the window: their rows follow the new interpolation
        for (int[] l : map.layout.polygons) {
            for (int v : l) {
                if (Arrays.binarySearch(candidates, v) < 0) {
                    rows = grow(rows, n);
                    rows[n++] = v;
                }
            }
        }
        lastRows = n;
        return Arrays.copyOf(rows, n);
    }

    /**
     * Writes into {@code rows} the vertices of {@code candidates} on a contour polygon or moved in the
     * flattening by more than {@link #FLAT_TOLERANCE} since their row of M, marks their rows as
     * computed at the current flat position, and returns how many.
     */
    private int selectMovedRows(int[] candidates, int[] rows) {
        boolean[] onPoly = onPolygon();
        double[] flat = map.flatUV, rowFlat = map.rowFlat;
        int n = 0;
        double tol2 = FLAT_TOLERANCE * FLAT_TOLERANCE;
        for (int v : candidates) {
            double du = flat[2 * v] - rowFlat[2 * v], dv = flat[2 * v + 1] - rowFlat[2 * v + 1];
            if (onPoly[v] || du * du + dv * dv > tol2) {
                rows[n++] = v;
                rowFlat[2 * v] = flat[2 * v];
                rowFlat[2 * v + 1] = flat[2 * v + 1];
            }
        }
        return n;
    }

    private static int[] grow(int[] a, int n) { return n < a.length ? a : Arrays.copyOf(a, Math.max(16, 2 * a.length)); }

    /** Whether each mesh vertex is on a contour polygon (cached per layout). */
    private boolean[] onPolygon() {
        List<int[]> polygons = map.layout.polygons;
        if (onPolyCache == null || onPolyFor != polygons) {
            onPolyFor = polygons;
            onPolyCache = new boolean[mesh.vertexCount()];
            for (int[] l : polygons) for (int v : l) onPolyCache[v] = true;
        }
        return onPolyCache;
    }

    /** Computes windowed rows of M split into the moving polygon part and the fixed part (default), or whole. */
    void splitRows(boolean split) { splitRows = split; }

    /** How many drag windows were built and factored. */
    int windowBuilds() { return window.builds(); }

    /** Unknowns of the last window built (0 before the first). */
    int windowUnknowns() { return window.lastUnknowns(); }

    /** How the last windowed step solved its window, or null without a window. */
    LocalReflattener.StepStats lastSolve() { return window.lastStep(); }

    /** Rows of M recomputed by the last drag step. */
    int lastRowCount() { return lastRows; }
}
