package org.facefit.ui.edit;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import javax.swing.undo.UndoableEdit;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.template.FeatureTemplate;
import org.joml.Vector3f;

/**
 * The editing controller of the 3D view and the texture panel. It holds the editing state that is not
 * part of the document (mode, selection, the active contour, a mesh point waiting for its texture end)
 * and one current {@link EditState} per surface; mouse events go to the state, and the states change
 * the {@link EditModel} live and post exactly one undoable edit per gesture to the {@link EditSink}.
 *
 * <p>Event thread only. Listeners hear every change of model or selection (repaint, table refresh).
 */
public final class EditController {
    /** A click this close (pixels) to a point grabs it. */
    public static final double POINT_PICK_RADIUS = 8;
    /** A click this close (pixels) to a projected template curve selects it. */
    public static final double CURVE_PICK_RADIUS = 8;
    /** A point counts as hidden when the surface in front is nearer than this fraction of its distance. */
    static final double OCCLUSION_SLACK = 0.01;
    /** Samples per template curve for drawing and picking. */
    public static final int CURVE_SAMPLES = 48;

    private final EditModel model;
    private final ViewPort view;
    private final MeshPicker picker = new MeshPicker();
    private EditSink sink;
    private Background background = Background.SYNCHRONOUS;
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();
    private EditMode mode = EditMode.VIEW;
    private EditState viewState, textureState;
    private int selectedId = -1;
    private SurfacePoint pending;
    private FeatureContour.Name activeContour;
    private String selectedTemplate, selectedCurve;
    private double texturePickRadius = POINT_PICK_RADIUS;
    private boolean depthDrag;
    /** A mesh point being dragged (drawn at the preview position until release), or -1. */
    private int previewId = -1;
    private SurfacePoint preview;

    public EditController(EditModel model, ViewPort view, EditSink sink) {
        this.model = model;
        this.view = view;
        this.sink = sink;
        viewState = new IdleViewState(this);
        textureState = new PickTexturePointState(this);
        model.setStop(() -> stopRequested);
        if (!model.templateNames().isEmpty()) {
            selectedTemplate = model.templateNames().get(0);
            List<String> curves = model.template(selectedTemplate).curveNames();
            // middle1 bounds the mouth opening: the curve the mouth contour is bound to (MappingSession.fitTemplates).
            selectedCurve = curves.contains("middle1") ? "middle1" : curves.get(0);
        }
    }

    public EditModel model() { return model; }
    public ViewPort view() { return view; }
    public MeshPicker picker() { return picker; }
    public EditSink sink() { return sink; }
    public void setSink(EditSink s) { sink = s; }
    public Background background() { return background; }

    private boolean busy;

    /** True while slow mapping work runs in the background: presses wait for it ({@link #stopBackground}). */
    public boolean isBusy() { return busy; }

    void setBusy(boolean b) {
        busy = b;
        changed();
    }
    public void setBackground(Background b) { background = b; }

    private DragSteps dragSteps = DragSteps.SYNCHRONOUS;
    private final List<Runnable> previewListeners = new CopyOnWriteArrayList<>();
    private String previewTemplateName;
    private FeatureTemplate previewTemplate;

    /** Who runs template drag steps (default: at once, on the calling thread; the window: a {@link DragWorker}). */
    public DragSteps dragSteps() { return dragSteps; }
    public void setDragSteps(DragSteps s) { dragSteps = s; }

    /**
     * During a template drag, the curves to draw for {@code template} follow the mouse at once, ahead of
     * the mapping (whose drag step may still run on the worker): a private copy with the newest
     * parameters. {@code null} ends the preview.
     */
    void setTemplatePreview(String template, FeatureTemplate copy) {
        previewTemplateName = copy == null ? null : template;
        previewTemplate = copy;
        for (Runnable l : previewListeners) l.run();
    }

    /** The template as drawn: the drag preview while one is shown, else the model's. */
    public FeatureTemplate templateForDrawing(String name) {
        return name.equals(previewTemplateName) ? previewTemplate : model.template(name);
    }

    /** Hears preview changes (only the dragged curves moved; the model may be busy on the drag worker: do not read it). */
    public void addPreviewListener(Runnable l) { previewListeners.add(l); }

    public void addListener(Runnable l) { listeners.add(l); }
    public void removeListener(Runnable l) { listeners.remove(l); }

    /** Tells the listeners that the model or the selection changed. */
    public void changed() {
        for (Runnable l : listeners) l.run();
    }

    private java.util.function.Consumer<String> reporter = msg -> { };
    private String lastProblem;

    /** Where one-line problems go (the status bar). */
    public void onProblem(java.util.function.Consumer<String> r) { reporter = r; }

    public String lastProblem() { return lastProblem; }

    void report(String problem) {
        lastProblem = problem;
        reporter.accept(problem);
        changed();
    }

    /**
     * Moves a mesh end through {@link #background()} and posts one {@link MoveMeshPointEdit}; a move the
     * mapping refuses is reported and leaves no edit.
     */
    void moveMeshPoint(int id, org.facefit.correspond.SurfacePoint before, org.facefit.correspond.SurfacePoint after) {
        finishInBackground(() -> model.moveMeshPoint(id, after), failure -> {
            if (failure != null) report("Cannot move point " + id + ": " + failure);
            else post(new MoveMeshPointEdit(this, id, before, after));
        });
    }

    /**
     * Ends a drag of the mapping through {@link #background()}: {@code endDrag} refactors the
     * flattening, rebuilds M and untangles (about 0.3 s on the embedded head, seconds at 50k vertices),
     * so in the window it runs off the event thread ({@link #isBusy()}); a press meanwhile stops its
     * untangle and waits for it ({@link #stopBackground}). {@code then} runs on the event thread when
     * it is done (the undo edit, the next state).
     */
    void endDragInBackground(Runnable then) {
        finishInBackground(model::endDrag, failure -> {
            then.run();
            if (failure != null) report("Could not finish the drag: " + failure);
        });
    }

    /**
     * After a release that left the mapping unsettled (a stopped untangle, see {@link #stopBackground})
     * and started no background work of its own: finishes it in the background, stoppable in turn.
     */
    void settleIfNeeded() {
        if (busy || viewState.isDragging() || textureState.isDragging() || model.isSettled()) return;
        finishInBackground(model::settle, failure -> {
            if (failure != null) report("Could not finish the mapping: " + failure);
        });
    }

    /**
     * Runs {@code work} through {@link #background()} while {@link #isBusy()}, then {@code done} on the
     * event thread with the failure's message (null: none), then a press that came meanwhile
     * ({@link #stopBackground}).
     */
    private void finishInBackground(Runnable work, java.util.function.Consumer<String> done) {
        setBusy(true);
        stopRequested = false;
        String[] failure = new String[1];
        background.run(() -> {
            try {
                work.run();
            } catch (RuntimeException e) {
                failure[0] = e.getMessage() == null ? e.toString() : e.getMessage();
            }
        }, () -> {
            busy = false;
            boolean stopped = stopRequested && model.wasStopped();
            stopRequested = false;
            done.accept(failure[0]);
            if (failure[0] == null && stopped) report("Untangle stopped for your next action: the folds show until it has run");
            changed();
            Runnable next = afterBackground;
            afterBackground = null;
            if (next != null) next.run();
        });
    }

    private volatile boolean stopRequested;
    private Runnable afterBackground;

    /**
     * A press while {@link #isBusy()}: asks the background work to stop early where it can (the
     * untangle at the end of a drag stops within milliseconds; the linear map with its folds shows
     * until the next release untangles again) and runs {@code then} on the event thread once the
     * work has ended — the mouse replays the press. Only the newest {@code then} runs. Returns false
     * when nothing runs in the background.
     */
    public boolean stopBackground(Runnable then) {
        if (!busy) return false;
        stopRequested = true;
        afterBackground = then;
        return true;
    }

    public void post(UndoableEdit e) {
        sink.post(e);
        changed();
    }

    // ------------------------------------------------------------ mode and states

    public EditMode mode() { return mode; }

    public void setMode(EditMode m) {
        viewState.escape();
        mode = m;
        setViewState(switch (m) {
            case VIEW -> new IdleViewState(this);
            case POINTS -> new PickMeshPointState(this);
            case TEMPLATE -> new PickTemplateState(this);
        });
        prepareSelectedDrag();
        changed();
    }

    public EditState viewState() { return viewState; }
    public EditState textureState() { return textureState; }

    public void setViewState(EditState s) {
        viewState.exit();
        viewState = s;
        s.enter();
    }

    public void setTextureState(EditState s) {
        textureState.exit();
        textureState = s;
        s.enter();
    }

    /** The state to return to after a gesture in the 3D view. */
    EditState idleViewState() {
        return switch (mode) {
            case VIEW -> new IdleViewState(this);
            case POINTS -> new PickMeshPointState(this);
            case TEMPLATE -> new PickTemplateState(this);
        };
    }

    /** Whether a left drag should orbit the camera (only in {@link EditMode#VIEW}, or over empty space). */
    public boolean cameraOwnsLeftButton() {
        return mode == EditMode.VIEW;
    }

    // ------------------------------------------------------------ selection

    public int selectedId() { return selectedId; }

    public void select(int id) {
        selectedId = id;
        changed();
    }

    public SurfacePoint pending() { return pending; }

    void setPending(SurfacePoint p) {
        pending = p;
        changed();
    }

    public FeatureContour.Name activeContour() { return activeContour; }

    /** Points added from now on go to this contour (null: to none). */
    public void setActiveContour(FeatureContour.Name c) {
        activeContour = c;
        changed();
    }

    public String selectedTemplate() { return selectedTemplate; }
    public String selectedCurve() { return selectedCurve; }

    public void selectCurve(String template, String curve) {
        selectedTemplate = template;
        selectedCurve = curve;
        prepareSelectedDrag();
        changed();
    }

    private java.util.function.Consumer<String> dragPreparer = t -> { };

    /**
     * Who builds a template's drag data ahead of the drag when it is selected in Template mode (the
     * window: {@code MappingSession.prepareDrag} on the drag worker, off the event thread), so that the
     * first drag step does not pay for it.
     */
    public void setDragPreparer(java.util.function.Consumer<String> p) {
        dragPreparer = p == null ? t -> { } : p;
    }

    private void prepareSelectedDrag() {
        if (mode == EditMode.TEMPLATE && !busy && selectedTemplate != null && model.templateNames().contains(selectedTemplate)) {
            dragPreparer.accept(selectedTemplate);
        }
    }

    /** Whether a plain template drag changes h (depth) instead of w. */
    public boolean depthDrag() { return depthDrag; }

    public void setDepthDrag(boolean on) {
        depthDrag = on;
        changed();
    }

    public double texturePickRadius() { return texturePickRadius; }

    /** The texture panel sets this from its zoom: {@link #POINT_PICK_RADIUS} screen pixels in texture pixels. */
    public void setTexturePickRadius(double r) { texturePickRadius = r; }

    public int previewId() { return previewId; }
    public SurfacePoint preview() { return preview; }

    void setPreview(int id, SurfacePoint p) {
        previewId = id;
        preview = p;
        changed();
    }

    /** After the mouth opened or closed: middle1/middle2 become middle and back; otherwise the first curve. */
    void keepCurveSelectionValid() {
        if (selectedTemplate == null || !model.templateNames().contains(selectedTemplate)) return;
        List<String> names = model.template(selectedTemplate).curveNames();
        if (names.contains(selectedCurve)) return;
        if (selectedCurve != null && selectedCurve.startsWith("middle") && names.contains("middle")) selectedCurve = "middle";
        else if ("middle".equals(selectedCurve) && names.contains("middle1")) selectedCurve = "middle1";
        else selectedCurve = names.get(0);
    }

    // ------------------------------------------------------------ hit tests

    /** The id of the correspondence whose mesh end projects within {@link #POINT_PICK_RADIUS} of (x, y), nearest first; -1 if none. */
    public int meshPointAt(double x, double y) {
        int best = -1;
        double bestD = POINT_PICK_RADIUS;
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
        org.facefit.mesh.RayMeshIntersector.Hit hit = picker.hit(model.mesh(), view, s.x, s.y);
        if (hit == null) return false;
        // Ray origins are on the near plane (JOML unprojectRay): measure from there.
        org.joml.Vector3fc o = view.ray(s.x, s.y).origin();
        double own = Math.sqrt((p[0] - o.x()) * (p[0] - o.x()) + (p[1] - o.y()) * (p[1] - o.y()) + (p[2] - o.z()) * (p[2] - o.z()));
        return hit.distance() < own - OCCLUSION_SLACK * own;
    }

    /** The id of the correspondence whose texture end is within {@link #texturePickRadius()} of (tx, ty); -1 if none. */
    public int texturePointAt(double tx, double ty) {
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

    /** A template curve near a window point. */
    public record CurveHit(String template, String curve, double distancePixels) { }

    /** The template curve whose projected polyline passes nearest (x, y), within {@link #CURVE_PICK_RADIUS}; null if none. */
    public CurveHit curveAt(double x, double y) {
        CurveHit best = null;
        for (String t : model.templateNames()) {
            FeatureTemplate tpl = model.template(t);
            List<String> names = tpl.curveNames();
            List<ParabolicCurve3D> curves = tpl.curves();
            for (int i = 0; i < curves.size(); i++) {
                double d = screenDistance(curves.get(i).sampleByArcLength(CURVE_SAMPLES), x, y);
                if (d <= CURVE_PICK_RADIUS && (best == null || d < best.distancePixels())) best = new CurveHit(t, names.get(i), d);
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

    // ------------------------------------------------------------ commands (menus, keys, spinners)

    /** Deletes the selected correspondence (one undoable edit). */
    public void deleteSelection() {
        if (selectedId < 0 || !model.correspondences().contains(selectedId)) return;
        Snapshot before = Snapshot.of(model);
        try {
            model.removeCorrespondence(selectedId);
        } catch (IllegalArgumentException e) {
            report("Cannot delete point " + selectedId + ": " + e.getMessage());
            return;
        }
        selectedId = -1;
        post(new CorrespondencesEdit("Delete point", this, before, Snapshot.of(model)));
    }

    /** Sets one named parameter of a template outside a drag (a spinner): one undoable edit. */
    public void setTemplateParameter(String template, String parameter, double value) {
        if (busy) { report("Busy finishing the last change: try again in a moment"); return; }
        FeatureTemplate t = model.template(template);
        double[] before = t.parameters();
        int k = t.parameterNames().indexOf(parameter);
        if (k < 0) throw new IllegalArgumentException("template " + template + " has no parameter " + parameter);
        if (before[k] == value) return;
        double[] after = before.clone();
        after[k] = value;
        try {
            model.setTemplate(template, after);
        } catch (IllegalArgumentException e) {
            model.setTemplate(template, before);
            report(e.getMessage());
            return;
        }
        post(new TemplateEdit("Change " + parameter, this, template, before, after));
    }

    /** Opens or closes a template (the mouth): one undoable edit. */
    public void setOpen(String template, boolean open) {
        if (model.isOpen(template) == open) return;
        double[] before = model.template(template).parameters();
        model.setOpen(template, open);
        keepCurveSelectionValid();
        post(new OpenCloseEdit(this, template, open, before, model.template(template).parameters()));
    }

    // ---- replacement when the window rebuilds the session (EditTools) ----
    private EditController successor;
    private boolean retired;

    /** This controller, or the one that replaced it when the session was rebuilt (followed to the newest). */
    public EditController current() {
        EditController c = this;
        while (c.successor != null) c = c.successor;
        return c;
    }

    /** False once the window dropped this controller and before a successor exists (a rebuild is running or failed). */
    public boolean isLive() { return !retired; }

    /** The window dropped this controller (its session is being rebuilt). */
    void retire() { retired = true; }

    /** The rebuilt session's controller takes this one's edits. */
    void replacedBy(EditController next) {
        if (next != this) successor = next;
    }
}
