package org.facefit.ui.edit;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;

import javax.swing.undo.UndoableEdit;

import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.template.FeatureTemplate;

/**
 * The editing controller of the 3D view and the texture panel. It holds the editing state that is not
 * part of the document (the mode, the {@link EditSelection}) and one current {@link EditState} per
 * surface; mouse events go to the state, and the states change the {@link EditModel} live and post
 * exactly one undoable edit per gesture to the {@link EditSink}. Hit tests are {@link EditPicking}'s,
 * slow mapping work runs through {@link BackgroundWork}.
 *
 * <p>Event thread only. Listeners hear every change of model or selection (repaint, table refresh).
 */
public final class EditController {
    /** A click this close (pixels) to a point grabs it. */
    public static final double POINT_PICK_RADIUS = 8;
    /** A click this close (pixels) to a projected template curve selects it. */
    public static final double CURVE_PICK_RADIUS = 8;
    /** Samples per template curve for drawing and picking. */
    public static final int CURVE_SAMPLES = 48;

    private final EditModel model;
    private final ViewPort view;
    private final MeshPicker picker = new MeshPicker();
    private final EditSelection selection;
    private final EditPicking picking;
    private final EditCommands commands;
    private final BackgroundWork work = new BackgroundWork(this);
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();
    private EditSink sink;
    private DragSteps dragSteps = DragSteps.SYNCHRONOUS;
    private EditMode mode = EditMode.VIEW;
    private EditState viewState, textureState;
    private Consumer<String> dragPreparer = t -> { };
    private Consumer<String> reporter = msg -> { };
    private String lastProblem;
    /** The controller that took over when the window rebuilt the session (EditTools), or null. */
    private EditController successor;
    private boolean retired;
    /** The template curve under the mouse in Template mode (drawn highlighted), or null. */
    private CurveHit hover;
    private Consumer<CurveHit> hoverListener = h -> { };
    private SuggestionMarks suggestions = new SuggestionMarks();

    /** A template curve near a window point. */
    public record CurveHit(String template, String curve, double distancePixels) { }

    public EditController(EditModel model, ViewPort view, EditSink sink) {
        this.model = model;
        this.view = view;
        this.sink = sink;
        selection = new EditSelection(model);
        picking = new EditPicking(model, view, picker);
        commands = new EditCommands(this, model, selection);
        viewState = new IdleViewState(this);
        textureState = new PickTexturePointState(this);
        model.setStop(work::stopRequested);
    }

    public EditModel model() { return model; }
    public ViewPort view() { return view; }
    public MeshPicker picker() { return picker; }
    public EditSink sink() { return sink; }
    public void setSink(EditSink s) { sink = s; }
    public Background background() { return work.background(); }
    public void setBackground(Background b) { work.setBackground(b); }

    /** True while slow mapping work runs in the background: presses wait for it ({@link #stopBackground}). */
    public boolean isBusy() { return work.isBusy(); }

    void setBusy(boolean b) { work.setBusy(b); }

    /** Who runs template drag steps (default: at once, on the calling thread; the window: a {@link DragWorker}). */
    public DragSteps dragSteps() { return dragSteps; }
    public void setDragSteps(DragSteps s) { dragSteps = s; }

    /**
     * During a template drag, the curves to draw for {@code template} follow the mouse at once, ahead of
     * the mapping (whose drag step may still run on the worker): a private copy with the newest
     * parameters. {@code null} ends the preview.
     */
    void setTemplatePreview(String template, FeatureTemplate copy) { selection.setTemplatePreview(template, copy); }

    /** The template as drawn: the drag preview while one is shown, else the model's. */
    public FeatureTemplate templateForDrawing(String name) { return selection.templateForDrawing(name); }

    /** Hears preview changes (only the dragged curves moved; the model may be busy on the drag worker: do not read it). */
    public void addPreviewListener(Runnable l) { selection.addPreviewListener(l); }

    public void addListener(Runnable l) { listeners.add(l); }
    public void removeListener(Runnable l) { listeners.remove(l); }

    /** Tells the listeners that the model or the selection changed. */
    public void changed() {
        for (Runnable l : listeners) l.run();
    }

    /** Where one-line problems go (the status bar). */
    public void onProblem(Consumer<String> r) { reporter = r; }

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
    void moveMeshPoint(int id, SurfacePoint before, SurfacePoint after) {
        work.run(() -> model.moveMeshPoint(id, after), failure -> {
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
        work.run(model::endDrag, failure -> {
            then.run();
            if (failure != null) report("Could not finish the drag: " + failure);
        });
    }

    /**
     * After a release that left the mapping unsettled (a stopped untangle, see {@link #stopBackground})
     * and started no background work of its own: finishes it in the background, stoppable in turn.
     */
    void settleIfNeeded() {
        if (work.isBusy() || viewState.isDragging() || textureState.isDragging() || model.isSettled()) return;
        work.run(model::settle, failure -> {
            if (failure != null) report("Could not finish the mapping: " + failure);
        });
    }

    /**
     * A press while {@link #isBusy()}: asks the background work to stop early where it can (the
     * untangle at the end of a drag stops within milliseconds; the linear map with its folds shows
     * until the next release untangles again) and runs {@code then} on the event thread once the
     * work has ended — the mouse replays the press. Only the newest {@code then} runs. Returns false
     * when nothing runs in the background.
     */
    public boolean stopBackground(Runnable then) { return work.stop(then); }

    public void post(UndoableEdit e) {
        sink.post(e);
        changed();
    }

    // ------------------------------------------------------------ mode and states

    public EditMode mode() { return mode; }

    public void setMode(EditMode m) {
        viewState.escape();
        if (m != EditMode.TEMPLATE) hover = null;
        mode = m;
        setViewState(idleViewState());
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

    public int selectedId() { return selection.selectedId(); }

    public void select(int id) {
        selection.select(id);
        changed();
    }

    public SurfacePoint pending() { return selection.pending(); }

    void setPending(SurfacePoint p) {
        selection.setPending(p);
        changed();
    }

    public FeatureContour.Name activeContour() { return selection.activeContour(); }

    /** Points added from now on go to this contour (null: to none). */
    public void setActiveContour(FeatureContour.Name c) {
        selection.setActiveContour(c);
        changed();
    }

    public String selectedTemplate() { return selection.selectedTemplate(); }
    public String selectedCurve() { return selection.selectedCurve(); }

    public void selectCurve(String template, String curve) {
        selection.selectCurve(template, curve);
        prepareSelectedDrag();
        changed();
    }

    /**
     * Who builds a template's drag data ahead of the drag when it is selected in Template mode (the
     * window: {@code MappingSession.prepareDrag} on the drag worker, off the event thread), so that the
     * first drag step does not pay for it.
     */
    public void setDragPreparer(Consumer<String> p) {
        dragPreparer = p == null ? t -> { } : p;
    }

    private void prepareSelectedDrag() {
        String t = selection.selectedTemplate();
        if (mode == EditMode.TEMPLATE && !work.isBusy() && t != null && model.templateNames().contains(t)) {
            dragPreparer.accept(t);
        }
    }

    /** Whether a plain template drag changes h (depth) instead of w. */
    public boolean depthDrag() { return selection.depthDrag(); }

    public void setDepthDrag(boolean on) {
        selection.setDepthDrag(on);
        changed();
    }

    public double texturePickRadius() { return picking.texturePickRadius(); }

    /** The texture panel sets this from its zoom: {@link #POINT_PICK_RADIUS} screen pixels in texture pixels. */
    public void setTexturePickRadius(double r) { picking.setTexturePickRadius(r); }

    public int previewId() { return selection.previewId(); }
    public SurfacePoint preview() { return selection.preview(); }

    void setPreview(int id, SurfacePoint p) {
        selection.setPreview(id, p);
        changed();
    }

    /** After the mouth opened or closed: middle1/middle2 become middle and back; otherwise the first curve. */
    void keepCurveSelectionValid() { selection.keepCurveSelectionValid(); }

    // ------------------------------------------------------------ hit tests

    /** The id of the correspondence whose mesh end projects within {@link #POINT_PICK_RADIUS} of (x, y), nearest first; -1 if none. */
    public int meshPointAt(double x, double y) { return picking.meshPointAt(x, y); }

    /** The id of the correspondence whose texture end is within {@link #texturePickRadius()} of (tx, ty); -1 if none. */
    public int texturePointAt(double tx, double ty) { return picking.texturePointAt(tx, ty); }

    /** The template curve whose projected polyline passes nearest (x, y), within {@link #CURVE_PICK_RADIUS}; null if none. */
    public CurveHit curveAt(double x, double y) { return picking.curveAt(x, y); }

    /**
     * The curve a press at (x, y) drags: the one chosen in the Curve box ({@link #selectedCurve()}) when it
     * passes within {@link #CURVE_PICK_RADIUS} (the mouth's curves start stacked on the lip line), else the nearest.
     */
    public CurveHit curveForPress(double x, double y) {
        String t = selectedTemplate(), c = selectedCurve();
        if (t != null && c != null && model.templateNames().contains(t) && model.template(t).curveNames().contains(c)) {
            double d = picking.screenDistance(model.template(t).curve(c).sampleByArcLength(CURVE_SAMPLES), x, y);
            if (d <= CURVE_PICK_RADIUS) return new CurveHit(t, c, d);
        }
        return curveAt(x, y);
    }

    /** The curve under the mouse (Template mode, no button held), or null. */
    public CurveHit hoverCurve() { return hover; }

    /** The mouse moved over the 3D view with no button held: highlights the curve a press would drag. */
    public void hoverAt(double x, double y) {
        CurveHit h = mode == EditMode.TEMPLATE && !work.isBusy() && !viewState.isDragging() ? curveForPress(x, y) : null;
        setHover(h);
    }

    void setHover(CurveHit h) {
        boolean same = h == null ? hover == null
                : hover != null && h.template().equals(hover.template()) && h.curve().equals(hover.curve());
        hover = h;
        if (same) return;
        hoverListener.accept(h);
        changed();
    }

    /** Hears the curve under the mouse change (null: none). */
    public void onHover(Consumer<CurveHit> l) { hoverListener = l == null ? h -> { } : l; }

    // ------------------------------------------------------------ commands (menus, keys, spinners)

    /**
     * Moves the texture points of the given correspondences at once (Edit → Suggest points) and marks
     * them suggested ({@link SuggestionMarks}): one re-map, one undoable edit that puts back the points
     * and the marks. Ids that no longer exist are skipped. Returns how many moved.
     */
    public int suggestTexturePoints(String name, java.util.Map<Integer, TexturePoint> points) {
        return commands.suggestTexturePoints(name, points);
    }

    /** Which points still sit where a suggestion put them (shared with the controllers that replace this one). */
    public SuggestionMarks suggestions() { return suggestions; }

    /** Uses the window's marks (they outlive the sessions). */
    public void setSuggestions(SuggestionMarks m) {
        suggestions = java.util.Objects.requireNonNull(m);
        changed();
    }

    /** Deletes the selected correspondence (one undoable edit). */
    public void deleteSelection() { commands.deleteSelection(); }

    /** Sets one named parameter of a template outside a drag (a spinner): one undoable edit. */
    public void setTemplateParameter(String template, String parameter, double value) {
        commands.setTemplateParameter(template, parameter, value);
    }

    /** Opens or closes a template (the mouth): one undoable edit. */
    public void setOpen(String template, boolean open) { commands.setOpen(template, open); }

    // ------------------------------------------------------------ replacement when the window rebuilds the session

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
        if (next == this) return;
        successor = next;
        next.suggestions = suggestions;
    }
}
