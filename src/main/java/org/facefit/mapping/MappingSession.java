package org.facefit.mapping;

import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.function.BooleanSupplier;
import org.facefit.correspond.TexturePointChecks;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.param.LocalReflattener;
import org.facefit.param.Parameterizer;
import org.facefit.param.WeightKind;
import org.facefit.param.untangle.Untangler;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;
import org.facefit.template.FeatureTemplate;
import org.facefit.template.TemplateFitter;

/**
 * The texture mapping of the FaceFit paper (§4.3, §4.4) as one object that the CLI and the desktop
 * app drive: a facade over parts with one job each, in one explicit {@link SessionState}.
 *
 * <p>Data flow: picking → correspondences → parameterization → UVs; drag → template parameters →
 * deformation → re-parameterization → remap → untangle. The parts, in that order:
 * <ul>
 * <li>the {@link Project}'s correspondences, edited through {@link CorrespondenceEdits};</li>
 * <li>{@link FaceLayout}: mesh and texture contours ({@link MappedContour}), face region, controls;</li>
 * <li>{@link FaceMap}: Floater flattening, the linear map {@code UV = M·T}, the interior constraints
 *     ({@link InteriorConstraints}), the rest of the head;</li>
 * <li>{@link UntangleStage} makes the UVs fold-free, {@link ShownMap} writes them to the mesh;</li>
 * <li>{@link TemplateSet} ({@link TemplateSlot}, {@link PhotoTemplateFit}): the fitted templates;</li>
 * <li>{@link TemplateDrag} (with {@link DragWindow}): drag step, re-flatten, remap, end of drag;</li>
 * <li>{@link MappingReport}: quality and snapshots; {@link StageClock}: timings and {@link Listener}s.</li>
 * </ul>
 *
 * <p>Calling order: {@code new MappingSession(project, mesh, textureWidth, textureHeight)} (the
 * session writes the mesh's positions during template drags and its UVs after every solve, bumping
 * their version counters); {@link #solve()} (precomputes lazily; #V by 2 UVs; {@link #linearUvs()}
 * before the untangle stage, which {@link #untangle(boolean)} switches off); interaction:
 * {@link #moveTexturePoint} then {@link #settle()} on release, {@link #moveMeshPoint},
 * {@link #addCorrespondence}, {@link #removeCorrespondence}; templates: {@link #fitTemplates()},
 * {@link #setTemplateParameters} per drag step, {@link #endDrag()} on release,
 * {@link #templateState()} / {@link #restoreTemplateState} for undo, {@link #setTemplateOpen};
 * {@link #quality()}, {@link #snapshot()}, {@link #timingsNanos()}.
 *
 * <p>Conventions: texture points in pixels (x right, y down, as in the project file); UVs in OBJ
 * convention {@code u = x/width, v = 1 − y/height}. The project's {@code mapping.parameterization}
 * chooses the flattening weights ({@link WeightKind}), {@code mapping.interpolateContours} whether
 * contour chain vertices are interpolated on the texture. Not thread-safe.
 */
public final class MappingSession {
    /** Barycentric (the paper's) or direct mapping. */
    public enum Variant { BARYCENTRIC, DIRECT }

    /** Stages whose durations {@link #timingsNanos()} reports (last run of each). */
    public enum Stage {
        CONTOURS, REGION, FLATTEN, LINEAR_MAP, EXTENSION_FACTOR, MAP, EXTEND, QUALITY, FIT_TEMPLATES, DEFORM,
        REFLATTEN, FLAT_SOLVE, MAP_ROWS, REMAP, DRAG_STEP, END_DRAG, TEXTURE_REMAP, UNTANGLE
    }

    /** Told after each stage, with the stage just done. */
    public interface Listener { void stageDone(Stage stage); }

    /** Template names used by {@link #fitTemplates()}. */
    public static final String MOUTH = "mouth", LEFT_EYE = "left-eye", RIGHT_EYE = "right-eye";
    /** Geodesic radius of a template's deformed region as a multiple of its half-width L. */
    public static final double TEMPLATE_REGION_RADIUS = 0.6;
    /** Points per template curve in {@link #snapshot()}. */
    public static final int TEMPLATE_SAMPLES = 24;

    private final Project project;
    private final Mesh mesh;
    private final MeshTopology topo;
    private final int width, height;
    private final StageClock clock = new StageClock();
    private final FaceMap map;
    private final UntangleStage untangle;
    private final ShownMap shown;
    private final TemplateSet templates;
    private final TemplateDrag drag;
    private final MappingReport report;
    private Variant variant = Variant.BARYCENTRIC;
    private Parameterizer.OrderingKind ordering = Parameterizer.OrderingKind.NESTED_DISSECTION;
    private SessionState state = SessionState.EMPTY;

    /**
     * @param project       correspondences, contours, mapping options (read at every precompute)
     * @param mesh          the head the project's vertex ids refer to (written: positions on drags, UVs)
     * @param textureWidth  texture size in pixels
     * @param textureHeight texture size in pixels
     */
    public MappingSession(Project project, Mesh mesh, int textureWidth, int textureHeight) {
        this.project = Objects.requireNonNull(project, "project");
        this.mesh = Objects.requireNonNull(mesh, "mesh");
        if (textureWidth <= 0 || textureHeight <= 0) {
            throw new IllegalArgumentException("texture size must be positive, got " + textureWidth + "x" + textureHeight);
        }
        this.width = textureWidth;
        this.height = textureHeight;
        this.topo = MeshTopology.of(mesh);
        this.map = new FaceMap(mesh, width, height, clock);
        this.untangle = new UntangleStage(mesh, topo);
        this.shown = new ShownMap(mesh, map, untangle, clock);
        this.templates = new TemplateSet(mesh, topo);
        this.drag = new TemplateDrag(mesh, topo, map, shown, clock);
        this.report = new MappingReport(mesh, map, shown, templates, clock, width, height);
    }

    public Project project() { return project; }
    public Mesh mesh() { return mesh; }
    public int textureWidth() { return width; }
    public int textureHeight() { return height; }
    public Variant variant() { return variant; }
    public Parameterizer.OrderingKind ordering() { return ordering; }
    public void addListener(Listener l) { clock.addListener(l); }
    public void removeListener(Listener l) { clock.removeListener(l); }
    /** Where the session is in its lifecycle ({@link SessionState} lists the transitions). */
    public SessionState state() { return state; }
    public boolean isPrecomputed() { return state.precomputed(); }
    /** Duration of the last run of each stage, nanoseconds (System.nanoTime). */
    public Map<Stage, Long> timingsNanos() { return clock.timings(); }

    /** Selects the variant; takes effect at the next {@link #precompute()} (called lazily by {@link #solve()}). */
    public MappingSession variant(Variant v) {
        if (v != variant) { variant = Objects.requireNonNull(v); state = SessionState.EMPTY; }
        return this;
    }

    /** Fill-reducing ordering of the flattening systems (for benchmarks); takes effect at the next precompute. */
    public MappingSession ordering(Parameterizer.OrderingKind k) {
        if (k != ordering) { ordering = Objects.requireNonNull(k); state = SessionState.EMPTY; }
        return this;
    }

    // ------------------------------------------------------------------ precompute, solve, untangle

    /**
     * Builds {@link FaceLayout}, flattening, M and the rest-of-head factorization ({@link FaceMap#precompute}).
     *
     * @throws IllegalArgumentException (one line) when the project cannot be mapped: no region contour, …
     */
    public void precompute() {
        state = SessionState.EMPTY;
        drag.abandon();
        TexturePointChecks.check(project.correspondences(), width, height);
        FaceLayout layout = FaceLayout.build(project, mesh, topo, clock);
        map.precompute(layout, project, variant, ordering);
        untangle.pins(layout.controlVertex, layout.polygons);
        state = SessionState.PRECOMPUTED;
    }

    /** Maps (precomputing first if needed), writes the mesh's UVs and returns a copy, #V by 2. */
    public double[] solve() {
        ensurePrecomputed();
        shown.remapAndUntangle();
        if (!state.dragging()) state = SessionState.MAPPED;
        return shown.uvs().clone();
    }

    private void ensurePrecomputed() { if (!state.precomputed()) precompute(); }
    private void ensureMapped() { if (!state.mapped()) solve(); }

    /** A copy of the current UVs (#V by 2); solves first if needed, extends a pending rest of the head. */
    public double[] uvs() {
        ensureMapped();
        shown.refreshRest();
        return shown.uvs().clone();
    }

    /** A copy of the linear map's UVs (#V by 2: face M·T, rest of the head), before the untangle stage. */
    public double[] linearUvs() {
        ensureMapped();
        shown.refreshRest();
        return map.uv.clone();
    }

    /** Switches the untangle stage (on by default; off: the paper's plain linear map). Re-solves when mapped. */
    public MappingSession untangle(boolean on) {
        untangle.enabled(on);
        if (state.mapped()) solve();
        return this;
    }

    /** Warm untangles (on by default, see {@link UntangleStage#run}); off, every untangle equals a fresh solve. */
    public MappingSession warmUntangle(boolean on) { untangle.warm(on); return this; }
    public boolean isUntangleOn() { return untangle.enabled(); }
    /** Ends a texture-point move (mouse release): {@link ShownMap#settle}; equals a fresh solve. */
    public void settle() { if (state.mapped()) shown.settle(); }
    /** Untangles end early once {@code stop} is true ({@link UntangleStage#stopWhen}); null: never stop. */
    public void setUntangleStop(BooleanSupplier stop) { untangle.stopWhen(stop); }
    /** Whether the last untangle was stopped early ({@link #setUntangleStop}). */
    public boolean untangleStopped() { return untangle.stopped(); }
    /** Whether the shown UVs are the untangle stage's result for the current linear map. */
    public boolean isSettled() { return shown.isSettled(); }
    /** What the last untangle did (null before the first). */
    public Untangler.Result untangleResult() { return untangle.lastResult(); }

    // ------------------------------------------------------------------ correspondences

    /** Moves a texture point (pixels) and remaps the face, rank one ({@link FaceMap#moveTexturePoint}). */
    public void moveTexturePoint(int id, double x, double y) {
        project.correspondences().moveTexturePoint(id, new TexturePoint(x, y));
        if (!state.precomputed()) { solve(); return; }
        long t0 = System.nanoTime();
        if (!shown.moveTexturePoint(id, x, y, state.mapped())) return;
        if (!state.mapped()) state = SessionState.MAPPED;
        clock.timeSince(Stage.TEXTURE_REMAP, t0);
        clock.fire(Stage.TEXTURE_REMAP);
    }

    /** Moves a mesh point of the project; precomputes and solves again. */
    public void moveMeshPoint(int id, SurfacePoint p) {
        project.correspondences().moveMeshPoint(id, p);
        remapAfterEdit();
    }

    /** Adds a correspondence to a contour at {@code indexInContour} (0 … size) and re-maps; returns its id. */
    public int addCorrespondence(FeatureContour.Name contour, int indexInContour, SurfacePoint meshPoint,
            TexturePoint texturePoint, String name) {
        int id = CorrespondenceEdits.addToContour(project, contour, indexInContour, meshPoint, texturePoint, name);
        remapAfterEdit();
        return id;
    }

    /** Adds a correspondence on no contour (inside the face an interior constraint, else ignored); returns its id. */
    public int addInteriorCorrespondence(SurfacePoint meshPoint, TexturePoint texturePoint, String name) {
        int id = project.correspondences().add(meshPoint, texturePoint, name).id();
        remapAfterEdit();
        return id;
    }

    /** Removes a correspondence (and its place in any contour) and re-maps. */
    public void removeCorrespondence(int id) {
        CorrespondenceEdits.remove(project, id);
        remapAfterEdit();
    }

    private void remapAfterEdit() {
        state = SessionState.EMPTY;
        solve();
    }

    // ------------------------------------------------------------------ the layout (precomputes if needed)

    /** The flattening weights in use ({@code mapping.parameterization}). */
    public WeightKind weightKind() { ensurePrecomputed(); return map.weightKind; }
    /** Whether chain vertices between feature points are interpolated ({@code mapping.interpolateContours}). */
    public boolean interpolatesContours() { ensurePrecomputed(); return map.layout.interpolateContours; }
    /** Ids of correspondences that do not drive the mapping (outside the region, …). */
    public List<Integer> ignoredCorrespondences() { ensurePrecomputed(); return map.layout.ignored; }
    /** Correspondence ids of the mapping's control points, in control order. */
    public int[] controlIds() { ensurePrecomputed(); return map.layout.controlIds.clone(); }
    public int regionTriangleCount() { ensurePrecomputed(); return map.layout.region.triangleIds().length; }
    /** Unknowns of the flattening system. */
    public int flatteningUnknowns() { ensurePrecomputed(); return map.flattener.unknownCount(); }
    /** Correspondence ids of the interior point constraints: controls {@code [contour controls, #controls)}, in order. */
    public List<Integer> interiorConstraintIds() { ensurePrecomputed(); return map.layout.interiorIds(); }
    /** Mesh vertices the interior constraints pin (a fold-free post-process must keep them), sorted. */
    public int[] interiorConstraintVertices() { ensurePrecomputed(); return map.layout.interiorVertices(); }

    // ------------------------------------------------------------------ report (solves if needed)

    /** Quality of the current UVs over all triangles (feature error against the controls' texture points). */
    public MappingQuality quality() { uvs(); return report.quality(mesh.triangles()); }
    /** Quality of the linear map (before the untangle stage), over all triangles or the face region's. */
    public MappingQuality linearQuality(boolean faceOnly) { uvs(); return report.linearQuality(faceOnly); }
    /** Every stage's data as copies. */
    public MappingSnapshot snapshot() { uvs(); return report.snapshot(TEMPLATE_SAMPLES); }
    /** The mean value weights (Floater 2003) of one vertex over its neighbours, on the current positions. */
    public MappingSnapshot.VertexWeights meanValueWeights(int vertex) { return report.meanValueWeights(vertex); }
    /** Quality over the face region's triangles only. */
    public MappingQuality faceQuality() { uvs(); return report.quality(map.layout.region.triangles()); }

    // ------------------------------------------------------------------ templates

    /** Fits the templates ({@link TemplateSet#fit}) from the current shape; the mesh is not moved. */
    public void fitTemplates() {
        ensurePrecomputed();
        templates.fit(map.layout, project, TEMPLATE_REGION_RADIUS, clock);
    }

    /** Template parameters read off the photo ({@link PhotoTemplateFit}); does not change the session. */
    public Map<String, double[]> textureTemplateParameters() {
        if (templates.isEmpty()) fitTemplates();
        return PhotoTemplateFit.parameters(templates, map);
    }

    /** Names of the fitted templates (mouth, left-eye, right-eye; those whose contours exist). */
    public List<String> templateNames() { return templates.names(); }
    /** A copy of a template with its current parameters and frame. */
    public FeatureTemplate template(String name) { return templates.slot(name).live.copy(); }
    /** Parameter names of a template ({@code L, w_<curve>, h_<curve>, …}). */
    public List<String> templateParameterNames(String name) { return templates.slot(name).live.parameterNames(); }
    public double[] templateParameters(String name) { return templates.slot(name).live.parameters(); }
    /** Parameters found by the fit, in the template's current open/closed state. */
    public double[] fittedTemplateParameters(String name) { return templates.fittedParameters(name); }
    /** Whether a template is open (§4.4: the open mouth has five curves; the eyes are always open). */
    public boolean isTemplateOpen(String name) { return templates.slot(name).live.isOpen(); }
    /** RMS / max distance of the fit. */
    public TemplateFitter.Result templateFit(String name) { return templates.slot(name).fit; }
    /** The undoable state: every template's parameters. */
    public TemplateState templateState() { return templates.state(); }

    /**
     * Opens or closes the mouth (§4.4): closing merges middle curves 1 and 2 at their mean as one drag
     * step and {@link #endDrag()}; opening splits them (mesh unchanged). Eyes cannot: IllegalArgumentException.
     */
    public void setTemplateOpen(String name, boolean open) {
        TemplateSlot s = templates.slot(name);
        if (!templates.needsSwitch(name, open)) return;
        if (!open) {
            setTemplateParameters(name, templates.mergedShape(name));
            endDrag();
        }
        s.live.setOpen(open);
    }

    /**
     * Restores a state from {@link #templateState()} (as drag steps, then {@link #endDrag()}). A vector
     * recorded in the other open/closed state of a mouth (its length tells) switches the state first.
     */
    public void restoreTemplateState(TemplateState state) {
        for (Map.Entry<String, double[]> e : state.parameters().entrySet()) {
            if (!templates.has(e.getKey())) continue;
            TemplateSlot s = templates.slot(e.getKey());
            if (e.getValue().length != s.live.parameterNames().size() && s.live.canClose()) {
                setTemplateOpen(e.getKey(), !s.live.isOpen());
            }
            setTemplateParameters(e.getKey(), e.getValue());
        }
        endDrag();
    }

    // ------------------------------------------------------------------ template drag

    /** One drag step ({@link TemplateDrag#step}); parameters equal to the current ones change nothing. */
    public void setTemplateParameters(String name, double[] params) {
        TemplateSlot s = templates.slot(name);
        templates.checkParameters(name, params);
        if (Arrays.equals(params, s.live.parameters())) return;
        ensurePrecomputed();
        if (!state.mapped()) solve();
        state = drag.step(s, params, state);
    }

    /** Builds a template's re-flatten window ahead of its drag ({@link TemplateDrag#prepare}; 0.4 s at 51k vertices). */
    public void prepareDrag(String name) {
        TemplateSlot s = templates.slot(name);
        ensurePrecomputed();
        if (!state.mapped()) solve();
        drag.prepare(s, state);
    }

    /** Ends a template drag ({@link TemplateDrag#end}); without one it is {@link #settle()} (a texture-point drag's end). */
    public void endDrag() {
        if (!state.dragging()) { settle(); return; }
        drag.end(state);
        state = SessionState.MAPPED;
    }

    /** Whether a drag step happened since the last {@link #endDrag()}. */
    public boolean isDragging() { return state.dragging(); }
    /** How many drag windows this session has built and factored. */
    public int dragWindowBuilds() { return drag.windowBuilds(); }
    /** Unknowns of the last drag's re-flatten window (0 before the first windowed step). */
    public int lastDragWindowUnknowns() { return drag.windowUnknowns(); }
    /** How the last windowed drag step solved its window (iterations, refactor), or null without a window. */
    public LocalReflattener.StepStats lastDragSolve() { return drag.lastSolve(); }
    /** Rows of M recomputed by the last drag step. */
    public int lastDragRowCount() { return drag.lastRowCount(); }
    /** Windowed drag rows of M split into moving and fixed parts (default) or computed whole (for tests). */
    MappingSession splitDragRows(boolean split) { drag.splitRows(split); return this; }
    /** The precompute's independent factorizations on their own threads (default) or one after the other (for tests). */
    MappingSession concurrentPrecompute(boolean on) { map.concurrent = on; state = SessionState.EMPTY; return this; }
}
