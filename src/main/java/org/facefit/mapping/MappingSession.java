package org.facefit.mapping;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import org.facefit.correspond.ContourPath;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TextureContour;
import org.facefit.correspond.TexturePoint;
import org.facefit.curve.CurveFrame;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.deform.RegionOfInterest;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.param.BarycentricMapper;
import org.facefit.param.BoundaryMapping;
import org.facefit.param.ContourInterpolation;
import org.facefit.param.DirectMapper;
import org.facefit.param.HoleTriangulation;
import org.facefit.param.LocalReflattener;
import org.facefit.param.MeanValueWeights;
import org.facefit.param.MeshRegion;
import org.facefit.param.Parameterizer;
import org.facefit.param.RestOfHead;
import org.facefit.param.WeightKind;
import org.facefit.param.untangle.Untangler;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;
import org.facefit.quality.MappingQualityMeter;
import org.facefit.template.EyeTemplate;
import org.facefit.template.FeatureTemplate;
import org.facefit.template.MouthTemplate;
import org.facefit.template.TemplateApplier;
import org.facefit.template.TemplateFitter;
import org.joml.Vector3d;

/**
 * The texture mapping of the FaceFit paper (§4.3, §4.4) as one object that the CLI and the desktop
 * app drive: correspondences of a {@link Project} → contours → flattened face → UVs of the whole
 * head, and templates that deform the mesh.
 *
 * <p>Calling order:
 * <ol>
 * <li>{@code new MappingSession(project, mesh, textureWidth, textureHeight)} — the session keeps the
 *     project and the mesh and writes into them (mesh positions during template drags, mesh UVs
 *     after every solve; their version counters are bumped).</li>
 * <li>{@link #precompute()}: mesh contours (shortest edge paths between consecutive feature points,
 *     {@link ContourPath}), texture contours (arc-length weights, {@link TextureContour}), the face
 *     region inside the {@code mapping.region} contour with the other closed contours (eyes, mouth) as
 *     holes ({@link MeshRegion#floodFill}), Floater mean-value flattening with the border on a circle
 *     ({@link Parameterizer}), the linear map {@code UV = M·T} ({@link BarycentricMapper}; or
 *     {@link DirectMapper} for {@link Variant#DIRECT}) and the factorization of the rest of the head.</li>
 * <li>{@link #solve()}: UVs of the face by M·T, of the rest of the head continuous with them (see
 *     {@link org.facefit.param.HeadExtension}), then made fold-free by the untangle stage
 *     ({@link org.facefit.param.untangle.Untangler}, Garanzha et al. 2021; controls and contours
 *     pinned; {@link #untangle(boolean)} switches it off); written to the mesh, returned as #V by 2.
 *     {@link #linearUvs()} is the linear map before it.</li>
 * <li>Interaction: {@link #moveTexturePoint} (M·T again, no refactorization; the shown map follows
 *     the linear change, {@link #settle()} on mouse release untangles again);
 *     {@link #moveMeshPoint}, {@link #addCorrespondence}, {@link #removeCorrespondence} (re-precompute).</li>
 * <li>Templates (§4.4): {@link #fitTemplates()} fits a {@link MouthTemplate} to the mouth contour and an
 *     {@link EyeTemplate} to each eye contour; {@link #setTemplateParameters} is one drag step (deform by
 *     {@link TemplateApplier}, re-flatten a window by {@link LocalReflattener} or globally by
 *     {@link Parameterizer#updateGeometry}, remap);
 *     {@link #endDrag()} refactors. {@link #templateState()} / {@link #restoreTemplateState} for undo.
 *     {@link #setTemplateOpen} opens or closes the mouth (middle curves 1 and 2 merged).</li>
 * <li>{@link #quality()}, {@link #snapshot()}, {@link #meanValueWeights(int)}, {@link #timingsNanos()}.</li>
 * </ol>
 *
 * <p>Conventions: texture points in pixels (x right, y down, as in the project file); UVs in OBJ
 * convention {@code u = x/width, v = 1 − y/height}. The project's {@code mapping.parameterization}
 * chooses the flattening weights ({@link WeightKind}), {@code mapping.interpolateContours} whether
 * contour chain vertices are interpolated on the texture. Correspondences inside the region on no
 * contour bounding it are interior point constraints ({@link InteriorConstraints},
 * {@link #interiorConstraintIds()}); those outside it do not drive the mapping (reported in
 * {@link #ignoredCorrespondences()}). Not thread-safe.
 */
public final class MappingSession {
    /** Barycentric (the paper's) or direct mapping. */
    public enum Variant { BARYCENTRIC, DIRECT }

    /** Stages whose durations {@link #timingsNanos()} reports (last run of each). */
    public enum Stage { CONTOURS, REGION, FLATTEN, LINEAR_MAP, EXTENSION_FACTOR, MAP, EXTEND, QUALITY,
        FIT_TEMPLATES, DEFORM, REFLATTEN, FLAT_SOLVE, MAP_ROWS, REMAP, DRAG_STEP, END_DRAG, TEXTURE_REMAP, UNTANGLE }

    /** Told after each stage, with the stage just done. */
    public interface Listener { void stageDone(Stage stage); }

    /** Template names used by {@link #fitTemplates()}. */
    public static final String MOUTH = "mouth", LEFT_EYE = "left-eye", RIGHT_EYE = "right-eye";
    /** Geodesic radius of a template's deformed region as a multiple of its half-width L. */
    public static final double TEMPLATE_REGION_RADIUS = 0.6;
    /** Points per template curve in {@link #snapshot()}. */
    public static final int TEMPLATE_SAMPLES = 24;

    private static final Vector3d UP = new Vector3d(0, 1, 0), OUT = new Vector3d(0, 0, 1);

    private final Project project;
    private final Mesh mesh;
    private final MeshTopology topo;
    private final int width, height;
    private Variant variant = Variant.BARYCENTRIC;
    private Parameterizer.OrderingKind ordering = Parameterizer.OrderingKind.MINIMUM_DEGREE;
    private final List<Listener> listeners = new CopyOnWriteArrayList<>();
    private final EnumMap<Stage, Long> timings = new EnumMap<>(Stage.class);

    // precomputed
    private boolean ready;
    private final List<ContourData> contours = new ArrayList<>();
    private int[] controlIds = new int[0];        // correspondence id of control k
    private int[] controlVertex = new int[0];
    private final List<Integer> ignored = new ArrayList<>();
    private MeshRegion region;
    private int[] outer;
    private List<int[]> polygons;      // the loops the linear map interpolates (coarse when !interpolateContours)
    private List<int[]> contourLoops;  // the full mesh contour loops
    private int contourControlCount;   // controls [0, n) are on contours, [n, #controls) interior constraints
    private List<InteriorConstraints.Point> interiorPoints = List.of();
    private InteriorConstraints interior;  // null without interior constraints
    private WeightKind weightKind = WeightKind.MEAN_VALUE;
    private boolean interpolateContours = true;
    private Parameterizer flattener;
    private double[] flatUV;
    private double[] circle;
    private ContourInterpolation interpolation;
    private BarycentricMapper mapper;
    private DirectMapper direct;
    private RestOfHead rest;
    private double[] rowFlat;        // flat positions each row of M was computed at
    private boolean mapExact = true;
    private int lastDragRows;
    private boolean deformInsideFace;
    /** A drag step recomputes a row of M when its vertex moved more than this in the flattening (unit-diameter disc). */
    public static final double DRAG_FLAT_TOLERANCE = 1e-4;
    /**
     * Relative residual at which a windowed drag step stops iterating (LocalReflattener's default
     * is 1e-10): measured on the 13k / 51k heads (mouth drag, L +2 %), 1e-7 moves the drag-step UVs by
     * 1e-6 / 0.022 px at 512² against 1e-10 and halves the iterations (6–7 → 3); endDrag is exact anyway.
     */
    public static final double DRAG_SOLVE_TOLERANCE = 1e-7;
    private double[] controls = new double[0];     // #controls by 2 UVs
    private double[] uv;             // the linear map (face M·T, rest of the head)
    private final UntangleStage untangle; // the fold-free map shown (see untangle())
    private boolean solved;
    private boolean restStale;       // a border texture point moved: the rest of the head waits for settle()/uvs()
    private boolean dragging;
    // windowed re-flatten of the drags (kept across drags of the same template)
    private final DragWindow dragWindow = new DragWindow();
    private boolean flatExact = true;  // flatUV is the exact global flattening of the current positions
    /**
     * Mean edge length (dm) of the mouth template's deformed region on the embedded head (0.0302
     * measured with the default project; the resolution {@link LocalReflattener#DEFAULT_MARGIN} was measured at, docs/benchmarks/reflatten.md).
     */
    static final double REFERENCE_EDGE = 0.030;
    /**
     * Margin of the drag window in head units: {@link LocalReflattener#DEFAULT_MARGIN} rings at the
     * embedded head's resolution. The ring count on the current mesh is this over the mean edge
     * length of the template's region, so a head subdivided k times gets about {@code 8 << k} rings.
     */
    public static final double WINDOW_MARGIN_WIDTH = LocalReflattener.DEFAULT_MARGIN * REFERENCE_EDGE;

    // templates
    private final Map<String, TemplateSlot> templates = new LinkedHashMap<>();

    private record ContourData(FeatureContour contour, ContourPath path, TextureContour texture) {}

    private static final class TemplateSlot {
        final FeatureTemplate live;
        final double[] fitted;
        final Map<String, int[]> contour;
        final TemplateApplier applier;
        final TemplateFitter.Result fit;
        final int[] corners;
        boolean insideFace;   // the deformed region touches no vertex of the rest of the head

        TemplateSlot(FeatureTemplate live, Map<String, int[]> contour, TemplateApplier applier, TemplateFitter.Result fit, int[] corners) {
            this.corners = corners;
            this.live = live;
            this.fitted = live.parameters();
            this.contour = contour;
            this.applier = applier;
            this.fit = fit;
        }
    }

    /**
     * @param project       correspondences, contours, mapping options (read at every precompute)
     * @param mesh          the head the project's vertex ids refer to (written: positions on drags, UVs)
     * @param textureWidth  texture size in pixels
     * @param textureHeight texture size in pixels
     */
    public MappingSession(Project project, Mesh mesh, int textureWidth, int textureHeight) {
        this.project = Objects.requireNonNull(project, "project");
        this.mesh = Objects.requireNonNull(mesh, "mesh");
        if (textureWidth <= 0 || textureHeight <= 0) throw new IllegalArgumentException("texture size must be positive, got " + textureWidth + "x" + textureHeight);
        this.width = textureWidth;
        this.height = textureHeight;
        this.topo = MeshTopology.of(mesh);
        this.uv = new double[2 * mesh.vertexCount()];
        this.untangle = new UntangleStage(mesh, topo);
    }

    public Project project() { return project; }
    public Mesh mesh() { return mesh; }
    public int textureWidth() { return width; }
    public int textureHeight() { return height; }
    public Variant variant() { return variant; }

    /** Selects the variant; takes effect at the next {@link #precompute()} (called lazily by {@link #solve()}). */
    public MappingSession variant(Variant v) {
        if (v != variant) { variant = Objects.requireNonNull(v); ready = false; }
        return this;
    }

    public Parameterizer.OrderingKind ordering() { return ordering; }

    /** Fill-reducing ordering of the flattening systems (for benchmarks); takes effect at the next precompute. */
    public MappingSession ordering(Parameterizer.OrderingKind k) {
        if (k != ordering) { ordering = Objects.requireNonNull(k); ready = false; }
        return this;
    }

    public void addListener(Listener l) { listeners.add(Objects.requireNonNull(l)); }
    public void removeListener(Listener l) { listeners.remove(l); }

    /** Whether {@link #precompute()} is up to date. */
    public boolean isPrecomputed() { return ready; }

    // ------------------------------------------------------------------ precompute / solve

    /**
     * Builds contours, region, flattening, the linear map and the rest-of-head factorization for the
     * current mesh positions and correspondences.
     *
     * @throws IllegalArgumentException (one line) when the project cannot be mapped: no region contour,
     *                                  unknown vertex, contours not connected on the mesh, …
     */
    public void precompute() {
        long t0 = System.nanoTime();
        contours.clear();
        ignored.clear();
        FeatureContour.Name regionName = project.mapping().region();
        FeatureContour border = project.contour(regionName).orElseThrow(() ->
                new IllegalArgumentException("the project has no " + regionName + " contour (the mapped region's border)"));
        if (!border.closed()) throw new IllegalArgumentException("the region contour " + regionName + " must be closed");
        for (Correspondence c : project.correspondences().all()) {
            if (!c.mesh().isValidFor(mesh)) throw new IllegalArgumentException("correspondence " + c.id() + ": mesh point " + c.mesh() + " is not on this mesh (" + mesh.vertexCount() + " vertices, " + mesh.triangleCount() + " triangles)");
        }
        contours.add(contourData(border));
        for (FeatureContour fc : project.contours()) {
            if (fc.name() == regionName || !fc.closed()) continue;
            contours.add(contourData(fc));
        }
        long t1 = System.nanoTime();
        time(Stage.CONTOURS, t0, t1);

        outer = contours.get(0).path.vertices();
        List<int[]> loops = new ArrayList<>();
        for (ContourData cd : contours) loops.add(cd.path.vertices());
        region = MeshRegion.floodFill(mesh, topo, loops, seedTriangle(outer, loops));
        // keep only contours bounding the region (a contour outside the face is not a hole)
        List<ContourData> kept = new ArrayList<>();
        for (ContourData cd : contours) {
            boolean in = true;
            for (int v : cd.path.vertices()) in &= region.contains(v);
            if (in) kept.add(cd);
        }
        if (kept.isEmpty() || kept.get(0) != contours.get(0)) throw new IllegalArgumentException("the " + regionName + " contour does not bound the region found inside it");
        contours.retainAll(kept);
        polygons = new ArrayList<>();
        List<int[]> controlsOnLoops = new ArrayList<>();
        List<Integer> ids = new ArrayList<>();
        for (ContourData cd : contours) {
            polygons.add(cd.path.vertices());
            controlsOnLoops.add(cd.path.featureIndices());
            ids.addAll(cd.contour.ids());
        }
        contourControlCount = ids.size();
        interiorPoints = interiorCandidates(ids, polygons);
        for (InteriorConstraints.Point ip : interiorPoints) ids.add(ip.id());
        controlIds = ids.stream().mapToInt(Integer::intValue).toArray();
        controlVertex = new int[controlIds.length];
        for (int k = 0; k < controlIds.length; k++) controlVertex[k] = project.correspondences().byId(controlIds[k]).mesh().nearestVertex(mesh);
        for (Correspondence c : project.correspondences().all()) if (!ids.contains(c.id())) ignored.add(c.id());
        long t2 = System.nanoTime();
        time(Stage.REGION, t1, t2);

        weightKind = WeightKind.ofProjectName(project.mapping().parameterization());
        interpolateContours = project.mapping().interpolateContours();
        flattener = new Parameterizer(ordering).weights(weightKind);
        flattener.precompute(mesh.positions(), flatteningRegion(), outer);
        contourLoops = polygons;
        if (!interpolateContours) {
            // only the feature points are constrained: the mapper sees the coarse feature polygons
            polygons = ContourInterpolation.featurePolygons(polygons, controlsOnLoops);
            controlsOnLoops = ContourInterpolation.everyVertex(polygons);
        }
        controls = new double[2 * controlIds.length];
        readControls();
        circle = borderPositions();
        flatUV = new double[2 * mesh.vertexCount()];
        flattener.solve(circle, flatUV);
        interpolation = ContourInterpolation.chordLength(mesh.positions(), polygons, controlsOnLoops);
        long t3 = System.nanoTime();
        time(Stage.FLATTEN, t2, t3);

        mapper = null;
        direct = null;
        if (variant == Variant.BARYCENTRIC) mapper = BarycentricMapper.precompute(flatUV, region, polygons, interpolation);
        else direct = DirectMapper.precompute(mesh.positions(), region, polygons, interpolation, ordering, weightKind);
        interior = interiorPoints.isEmpty() ? null
                : InteriorConstraints.precompute(mesh.positions(), region, contourLoops, interiorPoints, weightKind, ordering);
        rowFlat = flatUV.clone();
        mapExact = true;
        long t4 = System.nanoTime();
        time(Stage.LINEAR_MAP, t3, t4);

        rest = RestOfHead.precompute(mesh, region, ordering);
        time(Stage.EXTENSION_FACTOR, t4, System.nanoTime());
        untangle.pins(controlVertex, polygons);
        ready = true;
        solved = false;
    }

    /**
     * The region for the flattening: the face region with its holes (the inner contours: mouth,
     * eyes) closed by a triangulation of each contour ({@link HoleTriangulation}), so that the only
     * boundary is the pinned outer border. The flattened holes then keep their 3D corner angles; a
     * fan to a virtual centroid vertex opened the mouth corners from about 28° to more than 100°,
     * and mapping those onto the texture's sharp corners folded the corner fans (issue 3). A hole
     * whose loop is not a simple polygon in its plane stays open (closed by the Parameterizer's fan).
     */
    private MeshRegion flatteningRegion() {
        int[] rt = region.triangles();
        int[] ids = region.triangleIds();
        List<int[]> fill = new ArrayList<>();
        int extra = 0;
        for (int l = 1; l < polygons.size(); l++) {
            int[] loop = polygons.get(l);
            if (!runsWithRegion(rt, loop[0], loop[1])) loop = reversed(loop);
            int[] t;
            try {
                t = HoleTriangulation.fill(mesh.positions(), loop);
            } catch (IllegalArgumentException notSimple) {
                // a contour with few feature points may cut across its opening so that the loop
                // is no simple polygon in its plane: leave that hole open, the Parameterizer then
                // closes it by a virtual centroid vertex as before
                continue;
            }
            fill.add(t);
            extra += t.length;
        }
        if (extra == 0) return region;
        int[] tris = Arrays.copyOf(mesh.triangles(), mesh.triangles().length + extra);
        int w = mesh.triangles().length;
        for (int[] t : fill) { System.arraycopy(t, 0, tris, w, t.length); w += t.length; }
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

    /** The outer border on a circle of radius ½ about (½, ½), by chord length (convex: Floater's embedding condition). */
    private double[] borderPositions() {
        return BoundaryMapping.toCircle(mesh.positions(), outer, 0.5, 0.5, 0.5);
    }

    private ContourData contourData(FeatureContour fc) {
        ContourPath path;
        try {
            path = ContourPath.of(mesh, topo, fc, project.correspondences());
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("contour " + fc.name() + ": " + e.getMessage(), e);
        }
        return new ContourData(fc, path, TextureContour.of(path));
    }

    /** A triangle inside the border and outside the inner contours: at the vertex farthest out of the face (+z) among those enclosed. */
    private int seedTriangle(int[] border, List<int[]> loops) {
        boolean[] onContour = new boolean[mesh.vertexCount()];
        for (int[] l : loops) for (int v : l) onContour[v] = true;
        // the border's centroid direction: take the vertex nearest the border centroid pushed out along +z
        double cx = 0, cy = 0, cz = 0;
        for (int v : border) { cx += mesh.x(v); cy += mesh.y(v); cz += mesh.z(v); }
        cx /= border.length; cy /= border.length; cz /= border.length;
        int best = -1;
        double bestScore = Double.NEGATIVE_INFINITY;
        int[] tris = mesh.triangles();
        for (int t = 0; t < mesh.triangleCount(); t++) {
            int a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
            if (onContour[a] || onContour[b] || onContour[c]) continue;
            double x = (mesh.x(a) + mesh.x(b) + mesh.x(c)) / 3, y = (mesh.y(a) + mesh.y(b) + mesh.y(c)) / 3, z = (mesh.z(a) + mesh.z(b) + mesh.z(c)) / 3;
            double score = (z - cz) - Math.hypot(x - cx, y - cy);
            if (score > bestScore) { bestScore = score; best = t; }
        }
        if (best < 0) throw new IllegalArgumentException("no triangle inside the region contour");
        return best;
    }

    private void readControls() {
        for (int k = 0; k < controlIds.length; k++) {
            TexturePoint tp = project.correspondences().byId(controlIds[k]).texture();
            controls[2 * k] = tp.u(width);
            controls[2 * k + 1] = tp.v(height);
        }
    }

    /** Maps (precomputing first if needed), writes the mesh's UVs and returns a copy, #V by 2. */
    public double[] solve() {
        if (!ready) precompute();
        remap(Stage.MAP);
        runUntangle();
        return untangle.shown(uv).clone();
    }

    /** The untangle stage ({@link UntangleStage}) from the current linear map; writes the mesh's UVs. */
    private void runUntangle() {
        if (restStale && rest != null) { rest.solve(uv); restStale = false; }
        long t0 = System.nanoTime();
        untangle.run(uv);
        writeMeshUVs();
        time(Stage.UNTANGLE, t0, System.nanoTime());
    }

    private void remap(Stage stage) {
        long t0 = System.nanoTime();
        mapFace();
        long t1 = System.nanoTime();
        time(stage, t0, t1);
        if (rest != null && !(stage == Stage.REMAP && deformInsideFace && dragging)) { rest.solve(uv); restStale = false; }
        time(Stage.EXTEND, t1, System.nanoTime());
        writeMeshUVs();
        solved = true;
    }

    // the corner table last found equal to the triangles (identity cache: skips a #T·3 compare per remap)
    private int[] uvCornersChecked, uvTrianglesChecked;

    /** The face UVs from all controls: UV₀ = M·T of the contour controls, plus the interior constraints' correction. */
    private void mapFace() {
        double[] contourControls = interior == null ? controls : Arrays.copyOf(controls, 2 * contourControlCount);
        if (mapper != null) mapper.map(contourControls, uv);
        else direct.map(contourControls, uv);
        if (interior != null) interior.apply(controls, contourControlCount, uv);
    }

    /**
     * Correspondences that are no contour control: those inside the region (on no contour) become
     * interior constraints ({@link InteriorConstraints}), the others are reported as ignored.
     */
    private List<InteriorConstraints.Point> interiorCandidates(List<Integer> contourIds, List<int[]> loops) {
        boolean[] onContour = new boolean[mesh.vertexCount()];
        for (int[] l : loops) for (int v : l) onContour[v] = true;
        List<Integer> cand = new ArrayList<>();
        List<SurfacePoint> pts = new ArrayList<>();
        for (Correspondence c : project.correspondences().all()) {
            if (contourIds.contains(c.id())) continue;
            cand.add(c.id());
            pts.add(c.mesh());
        }
        return InteriorConstraints.select(mesh, region, onContour, cand.stream().mapToInt(Integer::intValue).toArray(), pts);
    }

    private void writeMeshUVs() {
        double[] uv = untangle.shown(this.uv);
        double[] tc = mesh.texCoords();
        int[] corners = mesh.triangleTexCoords();
        boolean same = corners != null && corners == uvCornersChecked && mesh.triangles() == uvTrianglesChecked;
        if (!same && corners != null && Arrays.equals(corners, mesh.triangles())) {
            uvCornersChecked = corners;
            uvTrianglesChecked = mesh.triangles();
            same = true;
        }
        if (tc != null && tc.length == uv.length && same) {
            System.arraycopy(uv, 0, tc, 0, uv.length);
            mesh.markTexCoordsChanged();
        } else {
            mesh.setTexCoords(uv.clone(), mesh.triangles().clone());
        }
    }

    /** A copy of the current UVs (#V by 2); solves first if needed. */
    public double[] uvs() {
        if (!ready || !solved) solve();
        refreshRest();
        return untangle.shown(uv).clone();
    }

    /**
     * Re-extends the rest of the head after border texture-point moves ({@link #moveTexturePoint}
     * defers it: a back-substitution over the whole rest of the head, 7 ms at 51k vertices, too
     * much for every mouse position); the shown map follows the change like a preview.
     */
    private void refreshRest() {
        if (!restStale) return;
        restStale = false;
        if (rest == null) return;
        double[] before = untangle.present() ? uv.clone() : null;
        rest.solve(uv);
        if (before != null) untangle.preview(before, uv);
        writeMeshUVs();
    }

    /** A copy of the linear map's UVs (#V by 2: face M·T, rest of the head), before the untangle stage. */
    public double[] linearUvs() {
        if (!ready || !solved) solve();
        refreshRest();
        return uv.clone();
    }

    /**
     * Switches the untangle stage (on by default): off, the linear map is shown, written and
     * measured (the paper's plain mapping). Re-solves when solved.
     */
    public MappingSession untangle(boolean on) {
        untangle.enabled(on);
        if (ready && solved) solve();
        return this;
    }

    /**
     * Warm untangles (on by default): after the first untangle, {@link #settle()} / {@link #endDrag()}
     * start from the previous fold-free map shifted by the change of the linear map (usually
     * fold-free already: no solve), instead of from the linear map. Off: every untangle is cold and
     * equals a fresh {@link #solve()}.
     */
    public MappingSession warmUntangle(boolean on) {
        untangle.warm(on);
        return this;
    }

    /** Whether the untangle stage is on. */
    public boolean isUntangleOn() { return untangle.enabled(); }

    /**
     * Ends an interactive texture-point move (the UI calls it on mouse release): while points move,
     * {@link #moveTexturePoint} only shifts the last fold-free map by the change of the linear map;
     * this recomputes the linear map in full (M·T, the rest of the head: a few ms, and bit-for-bit
     * the linear map of a fresh {@link #solve()}, not the rank-one updates' round-off) and untangles
     * it, so the result equals a fresh solve. A no-op when nothing moved since the last untangle.
     */
    public void settle() {
        if (!ready || !solved) return;
        if (restStale && !untangle.enabled()) refreshRest();
        if (untangle.isStale() || (untangle.enabled() && !untangle.present()) || restStale) {
            restStale = false;
            untangle.invalidate();
            remap(Stage.MAP);
            runUntangle();
        }
    }

    /**
     * Untangles (at the end of a drag, in {@link #settle}, after an edit) consult {@code stop} between
     * optimiser steps and end early once it is true: the linear map is then shown, {@link #isSettled()}
     * is false and {@link #untangleStopped()} true, and the next {@link #settle()} untangles again.
     * The editor stops a long untangle (≈ 20 s at 51k vertices after a drag) when the operator presses
     * again instead of making the press wait. Null: never stop.
     */
    public void setUntangleStop(java.util.function.BooleanSupplier stop) {
        untangle.stopWhen(stop);
    }

    /** Whether the last untangle was stopped early ({@link #setUntangleStop}). */
    public boolean untangleStopped() { return untangle.stopped(); }

    /** Whether the shown UVs are the untangle stage's result for the current linear map. */
    public boolean isSettled() { return !restStale && (!untangle.enabled() || (untangle.present() && !untangle.isStale())); }

    /** What the last untangle did (null before the first). */
    public Untangler.Result untangleResult() { return untangle.lastResult(); }

    // ------------------------------------------------------------------ correspondences

    /**
     * Moves a texture point (pixels) of the project and remaps the face: O(#V · 2) (UV = M·T, rank one).
     * The rest of the head, which depends on the face border's UVs only, is re-extended when the
     * move ends ({@link #settle()}, {@link #endDrag()}) or the UVs are read ({@link #uvs()}).
     */
    public void moveTexturePoint(int id, double x, double y) {
        project.correspondences().moveTexturePoint(id, new TexturePoint(x, y));
        if (!ready) { solve(); return; }
        long t0 = System.nanoTime();
        double[] before = untangle.present() && solved ? uv.clone() : null; // the shown map follows the linear change
        boolean any = false;
        for (int k = 0; k < controlIds.length; k++) {
            if (controlIds[k] != id) continue;
            double u = x / width, v = 1 - y / height;
            if (mapper != null && solved) {
                // rank-one: M[:,k]·Δ for a contour control (and its effect on the interior correction), K[:,c]·Δ for an interior one
                if (k < contourControlCount) {
                    mapper.moveControl(k, u, v, uv);
                    if (interior != null) interior.contourControlMoved(mapper, k, u - controls[2 * k], v - controls[2 * k + 1], uv);
                } else {
                    interior.targetMoved(k - contourControlCount, u - controls[2 * k], v - controls[2 * k + 1], uv);
                }
            }
            controls[2 * k] = u;
            controls[2 * k + 1] = v;
            any = true;
        }
        if (!any) return; // a correspondence that does not drive the mapping
        boolean onBorder = false;
        int borderControls = contours.get(0).contour.ids().size();
        for (int k = 0; k < borderControls; k++) onBorder |= controlIds[k] == id;
        boolean wasSolved = solved;
        if (mapper == null || !solved) mapFace();
        // the border's UVs depend only on the border's feature points (rows of C), and the rest of the
        // head only on the border's UVs: re-extend only when a border point moved
        // (without contour interpolation the border's chain vertices depend on every control)
        // (interactive: after a move of such a point the rest of the head is re-extended by settle(),
        // uvs() or linearUvs(), not per mouse position)
        if (rest != null && !wasSolved) rest.solve(uv);
        else if (rest != null && (onBorder || !interpolateContours)) restStale = true;
        if (before != null) untangle.preview(before, uv);
        else untangle.invalidate();
        writeMeshUVs();
        solved = true;
        time(Stage.TEXTURE_REMAP, t0, System.nanoTime());
        fire(Stage.TEXTURE_REMAP);
    }

    /** Moves a mesh point of the project; re-precomputes and solves. */
    public void moveMeshPoint(int id, SurfacePoint p) {
        project.correspondences().moveMeshPoint(id, p);
        ready = false;
        solve();
    }

    /**
     * Adds a correspondence to a contour at {@code indexInContour} (0 … size) and re-maps.
     *
     * @return the new correspondence's id
     */
    public int addCorrespondence(FeatureContour.Name contour, int indexInContour, SurfacePoint meshPoint, TexturePoint texturePoint, String name) {
        FeatureContour fc = project.contour(contour).orElseThrow(() -> new IllegalArgumentException("the project has no " + contour + " contour"));
        if (indexInContour < 0 || indexInContour > fc.size()) throw new IllegalArgumentException("index " + indexInContour + " is outside 0.." + fc.size());
        Correspondence c = project.correspondences().add(meshPoint, texturePoint, name);
        List<Integer> ids = new ArrayList<>(fc.ids());
        ids.add(indexInContour, c.id());
        project.setContour(fc.withIds(ids));
        ready = false;
        solve();
        return c.id();
    }

    /**
     * Adds a correspondence on no contour and re-maps: inside the face region it becomes an interior
     * point constraint, outside it is ignored ({@link #ignoredCorrespondences()}).
     *
     * @return the new correspondence's id
     */
    public int addInteriorCorrespondence(SurfacePoint meshPoint, TexturePoint texturePoint, String name) {
        Correspondence c = project.correspondences().add(meshPoint, texturePoint, name);
        ready = false;
        solve();
        return c.id();
    }

    /** Removes a correspondence (and its place in any contour) and re-maps. */
    public void removeCorrespondence(int id) {
        for (FeatureContour fc : project.contours()) {
            if (!fc.ids().contains(id)) continue;
            List<Integer> ids = new ArrayList<>(fc.ids());
            ids.remove(Integer.valueOf(id));
            if (fc.closed() && ids.size() < 3) throw new IllegalArgumentException("contour " + fc.name() + " would keep fewer than 3 points");
            project.setContour(fc.withIds(ids));
        }
        project.correspondences().remove(id);
        ready = false;
        solve();
    }

    /** The flattening weights in use ({@code mapping.parameterization} of the project, read at precompute). */
    public WeightKind weightKind() {
        if (!ready) precompute();
        return weightKind;
    }

    /** Whether chain vertices between feature points are interpolated on the texture ({@code mapping.interpolateContours}). */
    public boolean interpolatesContours() {
        if (!ready) precompute();
        return interpolateContours;
    }

    /**
     * Correspondence ids of the interior point constraints (in the region, on no contour bounding
     * it): controls {@code [contour controls, #controls)} of {@link #controlIds()}, in that order.
     */
    public List<Integer> interiorConstraintIds() {
        if (!ready) precompute();
        List<Integer> out = new ArrayList<>();
        for (InteriorConstraints.Point p : interiorPoints) out.add(p.id());
        return out;
    }

    /**
     * Mesh vertices the interior constraints pin (their own vertices: the vertex of a vertex point,
     * the corners off any contour of a triangle point), sorted; a fold-free post-process must keep
     * them, as it keeps the contour controls.
     */
    public int[] interiorConstraintVertices() {
        if (!ready) precompute();
        return interiorPoints.stream().flatMapToInt(p -> Arrays.stream(p.own())).sorted().distinct().toArray();
    }

    /**
     * Ids of correspondences that do not drive the mapping: outside the region (ears, …) or on a
     * contour bounding it without being one of its feature points.
     */
    public List<Integer> ignoredCorrespondences() {
        if (!ready) precompute();
        return List.copyOf(ignored);
    }

    /** Correspondence ids of the mapping's control points, in control order. */
    public int[] controlIds() {
        if (!ready) precompute();
        return controlIds.clone();
    }

    // ------------------------------------------------------------------ quality

    /** Quality of the current UVs over all triangles (feature error against the controls' texture points). */
    public MappingQuality quality() {
        return quality(mesh.triangles());
    }

    /** Quality over the face region's triangles only. */
    public MappingQuality faceQuality() {
        if (!ready) precompute();
        return quality(region.triangles());
    }

    /** Quality of the linear map (before the untangle stage), over all triangles or the face region's. */
    public MappingQuality linearQuality(boolean faceOnly) {
        uvs();
        return MappingQualityMeter.measure(mesh.positions(), faceOnly ? region.triangles() : mesh.triangles(), uv, controlVertex, controls, width, height);
    }

    private MappingQuality quality(int[] triangles) {
        uvs();
        long t0 = System.nanoTime();
        MappingQuality q = MappingQualityMeter.measure(mesh.positions(), triangles, untangle.shown(uv), controlVertex, controls, width, height);
        time(Stage.QUALITY, t0, System.nanoTime());
        return q;
    }

    // ------------------------------------------------------------------ templates

    /**
     * Fits the mouth template to the mouth contour ({@code MOUTH_INNER}, corners = correspondences
     * named ch_r/ch_l, else the contour's extreme vertices in x) and an eye template to each eye
     * contour (corners en_/ex_, else extremes), and precomputes their deformations (a geodesic region
     * of {@link #TEMPLATE_REGION_RADIUS}·L around each contour). The mesh is not moved. Refits (from
     * the current shape) when called again.
     */
    public void fitTemplates() {
        if (!ready) precompute();
        long t0 = System.nanoTime();
        templates.clear();
        for (ContourData cd : contours) {
            switch (cd.contour.name()) {
                case MOUTH_INNER, MOUTH_OUTER -> { if (!templates.containsKey(MOUTH)) fit(MOUTH, new MouthTemplate(CurveFrame.IDENTITY, 1), cd, "ch_r", "ch_l", MouthTemplate.MIDDLE1, MouthTemplate.MIDDLE2); }
                case LEFT_EYE -> fit(LEFT_EYE, new EyeTemplate(CurveFrame.IDENTITY, 1), cd, "en_l", "ex_l", EyeTemplate.UPPER, EyeTemplate.LOWER);
                case RIGHT_EYE -> fit(RIGHT_EYE, new EyeTemplate(CurveFrame.IDENTITY, 1), cd, "ex_r", "en_r", EyeTemplate.UPPER, EyeTemplate.LOWER);
                default -> { }
            }
        }
        time(Stage.FIT_TEMPLATES, t0, System.nanoTime());
        fire(Stage.FIT_TEMPLATES);
    }

    private void fit(String name, FeatureTemplate t, ContourData cd, String cornerA, String cornerB, String upperCurve, String lowerCurve) {
        int[] loop = cd.path.vertices();
        int a = namedVertex(cd, cornerA), b = namedVertex(cd, cornerB);
        if (a < 0 || b < 0 || a == b) {
            a = loop[0];
            b = loop[0];
            for (int v : loop) { if (mesh.x(v) < mesh.x(a)) a = v; if (mesh.x(v) > mesh.x(b)) b = v; }
        }
        if (mesh.x(a) > mesh.x(b)) { int s = a; a = b; b = s; } // x along the head's +x
        TemplateFitter.Halves h = TemplateFitter.splitClosedContour(mesh, loop, a, b, UP);
        Map<String, int[]> contour = new LinkedHashMap<>();
        contour.put(upperCurve, h.upper());
        contour.put(lowerCurve, h.lower());
        Map<String, double[]> pts = new LinkedHashMap<>();
        contour.forEach((k, v) -> pts.put(k, TemplateFitter.points(mesh, v)));
        TemplateFitter.Result r = new TemplateFitter().fit(t, pts, point(a), point(b), OUT);
        RegionOfInterest roi = RegionOfInterest.geodesic(mesh, topo, TemplateApplier.contourVertices(contour), TEMPLATE_REGION_RADIUS * t.halfWidth());
        TemplateApplier ap = TemplateApplier.precompute(mesh, topo, t, contour, roi, org.facefit.deform.LaplacianDeformer.Weights.COTANGENT);
        TemplateSlot slot = new TemplateSlot(t, contour, ap, r, new int[] {a, b});
        boolean inside = true;
        boolean[] onBorder = new boolean[mesh.vertexCount()];
        for (int v : outer) onBorder[v] = true;
        for (int v : roi.vertices()) inside &= region.contains(v) && !onBorder[v];
        slot.insideFace = inside;
        templates.put(name, slot);
    }

    /**
     * Template parameters read off the photo (the "with templates" adjustment of {@code ./facefit map}):
     * each template's texture contour is taken into the template's plane — origin at the midpoint of
     * its texture corners, x along them, y up in the image — and scaled to mesh units by the ratio of
     * the 3D to the texture distance between the eye templates' centres (1:1 with the fitted mouth
     * width when there are not two eyes). Then L = half the scaled corner distance and, per curve, w by
     * the same linear least squares as {@link TemplateFitter} (w = Σφb/Σφ², φ = 1 − (a/L)²); h (depth,
     * not visible in a photo) is kept. Does not change the session; returns name → parameters.
     */
    public Map<String, double[]> textureTemplateParameters() {
        if (templates.isEmpty()) fitTemplates();
        Map<String, double[]> out = new LinkedHashMap<>();
        double scale = Double.NaN;
        if (templates.containsKey(LEFT_EYE) && templates.containsKey(RIGHT_EYE)) {
            Vector3d cl = slot(LEFT_EYE).live.frame().centre(new Vector3d()), cr = slot(RIGHT_EYE).live.frame().centre(new Vector3d());
            double[] tl = textureCornerMid(slot(LEFT_EYE)), tr = textureCornerMid(slot(RIGHT_EYE));
            scale = cl.distance(cr) / Math.hypot(tl[0] - tr[0], tl[1] - tr[1]);
        }
        for (Map.Entry<String, TemplateSlot> e : templates.entrySet()) {
            TemplateSlot s = e.getValue();
            double[] ta = texturePointOfVertex(s.corners[0]), tb = texturePointOfVertex(s.corners[1]);
            double dx = tb[0] - ta[0], dy = -(tb[1] - ta[1]);
            double len = Math.hypot(dx, dy);
            double sc = Double.isNaN(scale) ? s.fitted[0] / (len / 2) : scale;
            double ex = dx / len, ey = dy / len; // x axis; y axis = (-ey, ex)
            double ox = (ta[0] + tb[0]) / 2, oy = (ta[1] + tb[1]) / 2;
            FeatureTemplate t = s.live.copy();
            t.setOpen(true);
            t.setParameters(s.fitted);
            double l = sc * len / 2;
            t.setHalfWidth(l);
            for (Map.Entry<String, int[]> c : s.contour.entrySet()) {
                double num = 0, den = 0;
                for (int v : c.getValue()) {
                    double[] tp = texturePointOfVertex(v);
                    double px = tp[0] - ox, py = -(tp[1] - oy);
                    double a = sc * (px * ex + py * ey), b = sc * (-px * ey + py * ex);
                    double phi = 1 - (a / l) * (a / l);
                    num += phi * b;
                    den += phi * phi;
                }
                if (den > 0) t.setCurveHeights(c.getKey(), num / den, t.curve(c.getKey()).h());
            }
            t.setOpen(s.live.isOpen());
            out.put(e.getKey(), t.parameters());
        }
        return out;
    }

    private double[] textureCornerMid(TemplateSlot s) {
        double[] a = texturePointOfVertex(s.corners[0]), b = texturePointOfVertex(s.corners[1]);
        return new double[] {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
    }

    /** Texture contour point (pixels) of a contour vertex, by the arc-length interpolation (§4.3). */
    private double[] texturePointOfVertex(int v) {
        int base = 0;
        for (ContourData cd : contours) {
            int[] vs = cd.path.vertices();
            for (int k = 0; k < vs.length; k++) {
                if (vs[k] != v) continue;
                int a = base + cd.texture.featureA(k), b = base + cd.texture.featureB(k);
                double wb = cd.texture.weightB(k);
                double u = (1 - wb) * controls[2 * a] + wb * controls[2 * b], vv = (1 - wb) * controls[2 * a + 1] + wb * controls[2 * b + 1];
                return new double[] {u * width, (1 - vv) * height};
            }
            base += cd.contour.ids().size();
        }
        throw new IllegalArgumentException("vertex " + v + " is on no contour");
    }

    private int namedVertex(ContourData cd, String name) {
        for (int id : cd.contour.ids()) {
            Correspondence c = project.correspondences().byId(id);
            if (name.equals(c.name())) return c.mesh().nearestVertex(mesh);
        }
        return -1;
    }

    private double[] point(int v) { return new double[] {mesh.x(v), mesh.y(v), mesh.z(v)}; }

    /** Names of the fitted templates (mouth, left-eye, right-eye; those whose contours exist). */
    public List<String> templateNames() { return List.copyOf(templates.keySet()); }

    /** A copy of a template with its current parameters and frame. */
    public FeatureTemplate template(String name) { return slot(name).live.copy(); }

    /** Parameter names of a template ({@code L, w_<curve>, h_<curve>, …}). */
    public List<String> templateParameterNames(String name) { return slot(name).live.parameterNames(); }

    /** Current parameters of a template. */
    public double[] templateParameters(String name) { return slot(name).live.parameters(); }

    /**
     * Parameters found by the fit (the undeformed mesh), in the template's current state: for a closed
     * mouth the fitted middle curves are merged at their mean, as {@link #setTemplateOpen} does.
     */
    public double[] fittedTemplateParameters(String name) {
        TemplateSlot s = slot(name);
        if (s.live.isOpen()) return s.fitted.clone();
        FeatureTemplate t = s.live.copy();
        t.setOpen(true);
        t.setParameters(s.fitted);
        t.setOpen(false);
        return t.parameters();
    }

    /** Whether a template is open (§4.4: the open mouth has five curves; the eyes are always open). */
    public boolean isTemplateOpen(String name) { return slot(name).live.isOpen(); }

    /**
     * Opens or closes a template (the mouth, FaceFit paper §4.4). Closing merges middle curves 1 and
     * 2 into one curve {@code middle} at their mean (w_middle = (w_middle1 + w_middle2)/2, likewise h):
     * the mesh is deformed to that shape and remapped as one drag step and {@link #endDrag()}, and the
     * parameter names become those of the closed state ({@code w_middle, h_middle} in place of the two
     * middle pairs). Opening splits {@code middle} into two equal curves: the shape, the mesh and the
     * UVs stay as they are, only the parameter names change. A no-op when already in that state; an
     * IllegalArgumentException for a template that cannot be closed (an eye).
     */
    public void setTemplateOpen(String name, boolean open) {
        TemplateSlot s = slot(name);
        if (!s.live.canClose()) throw new IllegalArgumentException("template '" + name + "' cannot be opened or closed (only the mouth)");
        if (open == s.live.isOpen()) return;
        if (!open) {
            FeatureTemplate merged = s.live.copy();
            merged.setOpen(false);
            setTemplateParameters(name, merged.expanded().parameters());
            endDrag();
        }
        s.live.setOpen(open);
    }

    /** RMS / max distance of the fit. */
    public TemplateFitter.Result templateFit(String name) { return slot(name).fit; }

    private TemplateSlot slot(String name) {
        TemplateSlot s = templates.get(name);
        if (s == null) throw new IllegalArgumentException("no template '" + name + "' (fitted: " + templates.keySet() + ")");
        return s;
    }

    /**
     * One drag step: sets a template's parameters, deforms the mesh (positions written, version
     * bumped), re-flattens — a window around the template's region when it stays inside the face
     * ({@link LocalReflattener}, factored at the drag's first step; see {@code reflattenLocally}),
     * else globally and iteratively with the last factorization as preconditioner — recomputes the
     * rows of the linear map that moved and remaps (UVs written). Parameters equal to the current
     * ones leave everything unchanged. {@link #endDrag()} makes flattening and map exact.
     */
    public void setTemplateParameters(String name, double[] params) {
        TemplateSlot s = slot(name);
        if (params.length != s.live.parameterNames().size()) throw new IllegalArgumentException(name + " has " + s.live.parameterNames().size() + " parameters " + s.live.parameterNames() + ", got " + params.length);
        for (double p : params) if (!Double.isFinite(p)) throw new IllegalArgumentException(name + ": parameters must be finite");
        if (Arrays.equals(params, s.live.parameters())) return;
        if (!ready) precompute();
        if (!solved) solve();
        long t0 = System.nanoTime();
        s.live.setParameters(params);
        deformInsideFace = s.insideFace;
        untangle.invalidate(); // the linear map is shown during a drag; endDrag() untangles
        s.applier.apply(s.live);
        long t1 = System.nanoTime();
        time(Stage.DEFORM, t0, t1);
        fire(Stage.DEFORM);
        if (!reflattenLocally(s, t1)) reflattenAndRemap(t1);
        dragging = true;
        time(Stage.DRAG_STEP, t0, System.nanoTime());
        fire(Stage.DRAG_STEP);
    }

    /**
     * The windowed drag step ({@link LocalReflattener}): only the flattening near the template's
     * deformed region is solved again (its outer ring held fixed), only the rows of M of window
     * vertices that moved more than {@link #DRAG_FLAT_TOLERANCE} (and the contour rows) are
     * recomputed and only those UVs remapped. Used when the template's region stays inside the face
     * (the face border, hence the circle and the rest of the head, do not move) and the variant is
     * barycentric; the window is built and factored at the first step of a drag with this template.
     *
     * @return false when the global path must be taken (then nothing was changed)
     */
    private boolean reflattenLocally(TemplateSlot s, long t1) {
        if (variant != Variant.BARYCENTRIC || !s.insideFace || mapper == null || dragWindow.failed(s)) return false;
        double[] p = mesh.positions();
        try {
            if (!hasWindow(s)) {
                if (!flatExact) return false; // mid-drag switch of template after a global step: keep it simple
                buildWindow(s);
            }
            dragWindow.solve(p, circle, flatUV);
        } catch (IllegalArgumentException e) {
            // the deformer moved a vertex outside the window's moved set: global path for this drag
            dragWindow.fail(s);
            return false;
        }
        flatExact = false;
        interpolation = ContourInterpolation.chordLength(p, polygons, featureIndexLists());
        long ts = System.nanoTime();
        time(Stage.FLAT_SOLVE, t1, ts);
        int[] window = dragWindow.vertices();
        int[] rows = changedRows(window);
        // only the recomputed rows' UVs change (written by the same pass); the face border and the rest of the head stay put
        mapper.updateRows(rows, flatUV, interpolation, uv, splitDragRows ? window : null);
        mapExact = false;
        long t2 = System.nanoTime();
        time(Stage.MAP_ROWS, ts, t2);
        time(Stage.REFLATTEN, t1, t2);
        if (interior != null) interior.rowsRemapped(rows, controls, contourControlCount, uv);
        writeMeshUVs();
        solved = true;
        long t3 = System.nanoTime();
        time(Stage.EXTEND, t3, t3);
        time(Stage.REMAP, t2, System.nanoTime());
        return true;
    }

    private boolean hasWindow(TemplateSlot s) { return dragWindow.has(s, flattener); }

    /** Builds and factors the drag window of a template (the "first step of a drag" cost). */
    private void buildWindow(TemplateSlot s) {
        dragWindow.build(s, flattener, s.applier.region().interior(), windowMargin(s), DRAG_SOLVE_TOLERANCE);
    }

    /** How many drag windows this session has built and factored (for tests of {@link #prepareDrag} and reuse). */
    public int dragWindowBuilds() { return dragWindow.builds(); }

    /**
     * Builds and factors the re-flatten window of a template ahead of its drag (0.4 s at 51k
     * vertices), so the first drag step does not: call it when the user picks the template (e.g. on
     * selection or hover, while idle). The window is kept after {@link #endDrag()} and reused by the
     * next drag of the same template (its factorization then preconditions the new geometry; it
     * refactors itself if the iteration stalls) until another template is dragged or the mapping is
     * precomputed again. No-op for templates that take the global path, or when already built.
     */
    public void prepareDrag(String name) {
        TemplateSlot s = slot(name);
        if (!ready) precompute();
        if (!solved) solve();
        if (variant != Variant.BARYCENTRIC || !s.insideFace || mapper == null || !flatExact || hasWindow(s)) return;
        try {
            buildWindow(s);
        } catch (IllegalArgumentException e) {
            dragWindow.drop();
        }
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

    /** Of {@code candidates}, the vertices whose flat position moved more than the tolerance since their row of M, plus contour vertices. */
    private int[] changedRows(int[] candidates) {
        int[] rows = new int[candidates.length];
        int n = selectMovedRows(candidates, rows);
        // contour vertices outside the window: their rows follow the new interpolation
        for (int[] l : polygons) for (int v : l) if (Arrays.binarySearch(candidates, v) < 0) { rows = grow(rows, n); rows[n++] = v; }
        lastDragRows = n;
        return Arrays.copyOf(rows, n);
    }

    /**
     * Writes into {@code rows} the vertices of {@code candidates} on a contour polygon or moved in the
     * flattening by more than {@link #DRAG_FLAT_TOLERANCE} since their row of M, marks their rows as
     * computed at the current flat position, and returns how many.
     */
    private int selectMovedRows(int[] candidates, int[] rows) {
        boolean[] onPoly = onPolygon();
        int n = 0;
        double tol2 = DRAG_FLAT_TOLERANCE * DRAG_FLAT_TOLERANCE;
        for (int v : candidates) {
            double du = flatUV[2 * v] - rowFlat[2 * v], dv = flatUV[2 * v + 1] - rowFlat[2 * v + 1];
            if (onPoly[v] || du * du + dv * dv > tol2) {
                rows[n++] = v;
                rowFlat[2 * v] = flatUV[2 * v];
                rowFlat[2 * v + 1] = flatUV[2 * v + 1];
            }
        }
        return n;
    }

    private static int[] grow(int[] a, int n) { return n < a.length ? a : Arrays.copyOf(a, Math.max(16, 2 * a.length)); }

    private boolean[] onPolyCache;
    private List<int[]> onPolyFor;

    /** Whether each mesh vertex is on a contour polygon (cached per precompute). */
    private boolean[] onPolygon() {
        if (onPolyCache == null || onPolyFor != polygons) {
            onPolyFor = polygons;
            onPolyCache = new boolean[mesh.vertexCount()];
            for (int[] l : polygons) for (int v : l) onPolyCache[v] = true;
        }
        return onPolyCache;
    }

    private void reflattenAndRemap(long t1) {
        double[] p = mesh.positions();
        flattener.updateGeometry(p);
        interpolation = ContourInterpolation.chordLength(p, polygons, featureIndexLists());
        circle = borderPositions();
        flattener.solve(circle, flatUV);
        flatExact = true;
        long ts = System.nanoTime();
        time(Stage.FLAT_SOLVE, t1, ts);
        if (variant == Variant.BARYCENTRIC) updateMapRows();
        else direct = DirectMapper.precompute(p, region, polygons, interpolation, ordering, weightKind);
        if (rest != null && !deformInsideFace) rest.updateGeometry(p);
        long t2 = System.nanoTime();
        time(Stage.MAP_ROWS, ts, t2);
        time(Stage.REFLATTEN, t1, t2);
        remap(Stage.REMAP);
        time(Stage.REMAP, t2, System.nanoTime());
    }


    /**
     * During a drag only the rows of M whose vertex moved in the flattening by more than
     * {@link #DRAG_FLAT_TOLERANCE} since its row was computed (and the contour vertices' rows) are
     * recomputed; {@link #endDrag()} rebuilds M exactly.
     */
    private void updateMapRows() {
        int[] rv = region.vertices();
        int[] rows = new int[rv.length];
        int n = selectMovedRows(rv, rows);
        lastDragRows = n;
        mapper.updateRows(flatUV, polygons, interpolation, Arrays.copyOf(rows, n));
        mapExact = false;
    }

    private List<int[]> featureIndexLists() {
        if (!interpolateContours) return ContourInterpolation.everyVertex(polygons);
        List<int[]> out = new ArrayList<>();
        for (ContourData cd : contours) out.add(cd.path.featureIndices());
        return out;
    }

    /**
     * Ends a drag: refactors the flattening for the new geometry, solves it globally when the drag
     * used a window, rebuilds M exactly and untangles (a no-op when nothing changed). Without a template
     * drag it is {@link #settle()}: the edit UI calls it when a texture-point drag ends.
     */
    public void endDrag() {
        if (!dragging) { settle(); return; } // the end of a texture-point drag (the UI calls endDrag on release)
        long t0 = System.nanoTime();
        flattener.commit();
        if (rest != null) rest.commit();
        if (!flatExact) {
            // the window's flattening (outer ring held fixed) → the exact global one
            flattener.solve(circle, flatUV);
            flatExact = true;
        }
        // the window is kept for the next drag of the same template
        dragWindow.clearFailure();
        if (!mapExact && mapper != null) {
            mapper = BarycentricMapper.precompute(flatUV, region, polygons, interpolation);
            rowFlat = flatUV.clone();
            mapExact = true;
            remap(Stage.REMAP);
        }
        if (interior != null) {
            // the interior constraints' bumps for the deformed mesh (equal to a fresh session's)
            interior = InteriorConstraints.precompute(mesh.positions(), region, contourLoops, interiorPoints, weightKind, ordering);
            remap(Stage.REMAP);
        }
        runUntangle();
        dragging = false;
        if (!interpolateContours && rest != null && deformInsideFace) {
            // the border's chain vertices moved with M: re-extend the rest of the head once
            rest.solve(uv);
            writeMeshUVs();
        }
        time(Stage.END_DRAG, t0, System.nanoTime());
        fire(Stage.END_DRAG);
    }

    /** Unknowns of the last drag's re-flatten window (0 before the first windowed step). */
    public int lastDragWindowUnknowns() { return dragWindow.lastUnknowns(); }

    private boolean splitDragRows = true;

    /**
     * Whether a windowed drag step computes its rows of M split into the moving polygon part (exact)
     * and the fixed part (interpolated; {@code BarycentricMapper.updateRows} with a window) — the
     * default — or over the whole polygon (exact, slower; for tests of the split).
     */
    MappingSession splitDragRows(boolean split) { this.splitDragRows = split; return this; }

    /** How the last windowed drag step solved its window (iterations, refactor), or null without a window. */
    public LocalReflattener.StepStats lastDragSolve() { return dragWindow.lastStep(); }

    /** Rows of M recomputed by the last drag step. */
    public int lastDragRowCount() { return lastDragRows; }

    /** Whether a drag step happened since the last {@link #endDrag()}. */
    public boolean isDragging() { return dragging; }

    /** The undoable state: every template's parameters. */
    public TemplateState templateState() {
        Map<String, double[]> m = new LinkedHashMap<>();
        templates.forEach((k, s) -> m.put(k, s.live.parameters()));
        return new TemplateState(m);
    }

    /**
     * Restores a state from {@link #templateState()} (as drag steps, then {@link #endDrag()}). A vector
     * recorded in the other open/closed state of a mouth (its length tells) switches the state first.
     */
    public void restoreTemplateState(TemplateState state) {
        for (Map.Entry<String, double[]> e : state.parameters().entrySet()) {
            if (!templates.containsKey(e.getKey())) continue;
            TemplateSlot s = templates.get(e.getKey());
            if (e.getValue().length != s.live.parameterNames().size() && s.live.canClose()) setTemplateOpen(e.getKey(), !s.live.isOpen());
            setTemplateParameters(e.getKey(), e.getValue());
        }
        endDrag();
    }

    // ------------------------------------------------------------------ snapshots

    /** Every stage's data as copies (precomputes and solves first if needed). */
    public MappingSnapshot snapshot() {
        uvs();
        double[] tex = new double[2 * controlIds.length];
        for (int k = 0; k < controlIds.length; k++) {
            tex[2 * k] = controls[2 * k] * width;
            tex[2 * k + 1] = (1 - controls[2 * k + 1]) * height;
        }
        List<MappingSnapshot.Contour> cs = new ArrayList<>();
        int base = 0;
        for (ContourData cd : contours) {
            int[] vs = cd.path.vertices();
            double[] p3 = new double[3 * vs.length];
            for (int k = 0; k < vs.length; k++) { p3[3 * k] = mesh.x(vs[k]); p3[3 * k + 1] = mesh.y(vs[k]); p3[3 * k + 2] = mesh.z(vs[k]); }
            double[] t2 = new double[2 * vs.length];
            for (int k = 0; k < vs.length; k++) {
                int a = base + cd.texture.featureA(k), b = base + cd.texture.featureB(k);
                double wb = cd.texture.weightB(k);
                t2[2 * k] = (1 - wb) * tex[2 * a] + wb * tex[2 * b];
                t2[2 * k + 1] = (1 - wb) * tex[2 * a + 1] + wb * tex[2 * b + 1];
            }
            cs.add(new MappingSnapshot.Contour(cd.contour.name().name(), vs, p3, t2, cd.path.featureIndices()));
            base += cd.contour.ids().size();
        }
        double[] poly = new double[2 * outer.length];
        for (int k = 0; k < outer.length; k++) { poly[2 * k] = flatUV[2 * outer[k]]; poly[2 * k + 1] = flatUV[2 * outer[k] + 1]; }
        Map<String, List<double[]>> tp = new LinkedHashMap<>();
        templates.forEach((k, s) -> {
            List<double[]> curves = new ArrayList<>();
            for (ParabolicCurve3D c : s.live.curves()) curves.add(c.sampleByArcLength(TEMPLATE_SAMPLES));
            tp.put(k, Collections.unmodifiableList(curves));
        });
        return new MappingSnapshot(controlVertex.clone(), controlIds.clone(), tex, List.copyOf(cs), region.triangleIds(), poly,
                flatUV.clone(), untangle.shown(uv).clone(), Collections.unmodifiableMap(tp));
    }

    /** The mean value weights (Floater 2003) of one vertex over its neighbours, on the current positions. */
    public MappingSnapshot.VertexWeights meanValueWeights(int vertex) {
        if (vertex < 0 || vertex >= mesh.vertexCount()) throw new IllegalArgumentException("vertex " + vertex + " is not one of the mesh's " + mesh.vertexCount());
        MeanValueWeights w = new MeanValueWeights(mesh.positions(), mesh.triangles(), mesh.vertexCount(), new int[] {vertex});
        int r = w.rowOf(vertex);
        int a = w.rowStart(r), b = w.rowStart(r + 1);
        int[] nb = new int[b - a];
        double[] lam = new double[b - a];
        for (int q = a; q < b; q++) { nb[q - a] = w.neighbor(q); lam[q - a] = w.lambda(r, q); }
        return new MappingSnapshot.VertexWeights(vertex, nb, lam);
    }

    /** Duration of the last run of each stage, nanoseconds (System.nanoTime). */
    public Map<Stage, Long> timingsNanos() { return Collections.unmodifiableMap(new EnumMap<>(timings)); }

    /** Number of face-region triangles (precomputes if needed). */
    public int regionTriangleCount() {
        if (!ready) precompute();
        return region.triangleIds().length;
    }

    /** Unknowns of the flattening system. */
    public int flatteningUnknowns() {
        if (!ready) precompute();
        return flattener.unknownCount();
    }

    private void time(Stage s, long t0, long t1) {
        timings.put(s, t1 - t0);
        if (s != Stage.DRAG_STEP && s != Stage.TEXTURE_REMAP && s != Stage.DEFORM && s != Stage.END_DRAG && s != Stage.FIT_TEMPLATES) fire(s);
    }

    private void fire(Stage s) {
        for (Listener l : listeners) l.stageDone(s);
    }
}
