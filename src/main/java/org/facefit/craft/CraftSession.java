package org.facefit.craft;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.ReferenceModel;
import org.facefit.mesh.Mesh;

/**
 * Crafting a face by pulling (the paper's §3): the object an interactive front end or a script
 * drives. It starts from the standard face and keeps the crafted face, the finished gestures and
 * an undo/redo history of whole gestures.
 *
 * <p>Calling order for one gesture:
 * <ol>
 * <li>{@link #beginCurvePull} (a contour curve and a point of its chain, §3.1) or
 * {@link #beginVertexPull} (pulling anywhere) with the {@link PullMode}: finds the SOI and the ROI
 * and factors Eq. 2 — the expensive part, once per gesture;</li>
 * <li>{@link #drag} as often as the pointer moves, each time with the TOTAL displacement of the
 * grabbed point since the begin (mesh units); each returns and shows the face for that pull
 * ({@link #mesh()} follows, its positions version bumped);</li>
 * <li>{@link #endPull} to keep the result as one undoable gesture, or {@link #cancelPull} to go back.</li>
 * </ol>
 * Between gestures: {@link #undo}, {@link #redo}, {@link #reset} (back to the standard face, itself
 * undoable), {@link #state} and {@link #restore} (saving and loading the crafted face). Calls out
 * of order throw IllegalStateException; {@link #isPulling} tells whether a gesture is open. Not
 * thread-safe: call from one thread (the event thread in the app; a drag step is milliseconds).
 */
public final class CraftSession {
    private final CraftFace face;
    private final double[] standard;
    private final CraftOptions options;
    private final ConstraintSet norms;
    private final CraftRectifier rectifier;
    private final Deque<Snapshot> undo = new ArrayDeque<>(), redo = new ArrayDeque<>();
    private List<CraftGesture> gestures = new ArrayList<>();
    private final Refinement refinement;
    private CraftDrag drag;

    private record Snapshot(double[] positions, List<CraftGesture> gestures) {
    }

    /**
     * A session on the reference face with the default face space's modes.
     *
     * @param space the two-level space in the reference topology, or null (then only {@link PullMode#NONE})
     * @param norms the anthropometric norms of FAE, or null (FAE off)
     */
    public CraftSession(ReferenceModel reference, FaceSpace space, ConstraintSet norms, CraftOptions options) {
        this(CraftFace.of(reference), space == null ? null : new CraftRectifier(space, reference), norms, options);
    }

    /** A session on any craft face (e.g. {@link CraftFace#subdivided}); {@code rectifier} may be null. */
    public CraftSession(CraftFace face, CraftRectifier rectifier, ConstraintSet norms, CraftOptions options) {
        this(face, null, rectifier, norms, options);
    }

    /**
     * A session on a subdivided face whose pulls are solved on its coarse level ({@link RefinedDrag}):
     * curve points index the coarse chains, a pulled vertex is mapped by {@link Refinement#coarseVertex}.
     */
    public CraftSession(Refinement refinement, CraftRectifier rectifier, ConstraintSet norms, CraftOptions options) {
        this(refinement.fine(), refinement, rectifier, norms, options);
    }

    private CraftSession(CraftFace face, Refinement refinement, CraftRectifier rectifier, ConstraintSet norms, CraftOptions options) {
        this.face = face;
        this.refinement = refinement;
        this.standard = face.mesh().positions().clone();
        this.options = options;
        this.norms = norms;
        this.rectifier = rectifier;
    }

    /** The face being crafted (its positions change with every step; do not change them yourself). */
    public Mesh mesh() { return face.mesh(); }

    /** The craft face (curves and landmarks). */
    public CraftFace face() { return face; }

    /** The current positions (a copy). */
    public double[] positions() { return face.mesh().positions().clone(); }

    /** The standard face (a copy). */
    public double[] standardFace() { return standard.clone(); }

    /** Whether the modes other than {@link PullMode#NONE} are available. */
    public boolean hasFaceSpace() { return rectifier != null; }

    public CraftOptions options() { return options; }

    /** Starts pulling point {@code index} of {@code curve}'s chain. */
    public CraftDrag beginCurvePull(ContourCurve curve, int index, PullMode mode) {
        int[] chain = (refinement == null ? face : refinement.coarse()).curve(curve);
        if (index < 0 || index >= chain.length) throw new IllegalArgumentException("curve " + curve + " has points 0.." + (chain.length - 1)
                + ", not " + index);
        return begin(PullHandle.curvePoint(curve, index, chain[index]), mode);
    }

    /** Starts pulling anywhere: one vertex. */
    public CraftDrag beginVertexPull(int vertex, PullMode mode) {
        int n = face.mesh().vertexCount();
        if (vertex < 0 || vertex >= n) {
            throw new IllegalArgumentException("vertex " + vertex + " is not one of the face's " + n + " vertices");
        }
        return begin(PullHandle.anywhere(refinement == null ? vertex : refinement.coarseVertex(vertex)), mode);
    }

    private CraftDrag begin(PullHandle h, PullMode mode) {
        if (drag != null) throw new IllegalStateException("a pull is already in progress");
        drag = refinement == null ? new PullDrag(face, face.mesh().positions(), h, mode, options, norms, rectifier)
                : new RefinedDrag(refinement, face.mesh().positions(), h, mode, options, norms, rectifier);
        return drag;
    }

    /** Whether a gesture is open. */
    public boolean isPulling() { return drag != null; }

    /** The open gesture's drag (for its stages: a {@link PullDrag}, or a {@link RefinedDrag} on a refined face), or null. */
    public CraftDrag currentDrag() { return drag; }

    /** One drag step with the total pull {@code d} (x y z); the face is updated and returned (a copy). */
    public double[] drag(double dx, double dy, double dz) {
        if (drag == null) throw new IllegalStateException("no pull in progress: begin one first");
        double[] p = drag.step(new double[] {dx, dy, dz});
        show(p);
        return p;
    }

    /** Keeps the open gesture's result as one undoable gesture. */
    public CraftGesture endPull() {
        if (drag == null) throw new IllegalStateException("no pull in progress");
        undo.push(new Snapshot(drag.before(), List.copyOf(gestures)));
        redo.clear();
        CraftGesture g = new CraftGesture(drag.handle(), drag.mode(), drag.pull());
        gestures.add(g);
        drag = null;
        return g;
    }

    /** Drops the open gesture: the face goes back to its state before the begin. */
    public void cancelPull() {
        if (drag == null) throw new IllegalStateException("no pull in progress");
        show(drag.before());
        drag = null;
    }

    public boolean canUndo() { return drag == null && !undo.isEmpty(); }

    public boolean canRedo() { return drag == null && !redo.isEmpty(); }

    /** Undoes the last gesture (or reset): the positions come back bit for bit. */
    public void undo() {
        if (!canUndo()) throw new IllegalStateException(drag != null ? "end the pull first" : "nothing to undo");
        redo.push(new Snapshot(positions(), List.copyOf(gestures)));
        apply(undo.pop());
    }

    /** Redoes the last undone gesture. */
    public void redo() {
        if (!canRedo()) throw new IllegalStateException(drag != null ? "end the pull first" : "nothing to redo");
        undo.push(new Snapshot(positions(), List.copyOf(gestures)));
        apply(redo.pop());
    }

    /** Back to the standard face (undoable). */
    public void reset() {
        if (drag != null) throw new IllegalStateException("end the pull first");
        undo.push(new Snapshot(positions(), List.copyOf(gestures)));
        redo.clear();
        apply(new Snapshot(standard.clone(), List.of()));
    }

    /** The gestures that made the current face, in order. */
    public List<CraftGesture> gestures() { return List.copyOf(gestures); }

    /**
     * The stages of the last gesture for teaching ({@link PullStages#of}): the pull replayed in
     * {@code steps} steps in every mode from the face it started from. Empty when the last step of
     * the history is not a pull (nothing pulled yet, a reset, an undo, a restored face), while a pull
     * is open, or on a refined face.
     */
    public java.util.Optional<PullStages> lastPullStages(int steps) {
        Snapshot top = undo.peek();
        if (drag != null || refinement != null || top == null || gestures.isEmpty() || top.gestures().size() != gestures.size() - 1) {
            return java.util.Optional.empty();
        }
        // the same gesture objects before it: a restored face with one gesture more is not a pull from the face before
        for (int i = 0; i < top.gestures().size(); i++) if (top.gestures().get(i) != gestures.get(i)) return java.util.Optional.empty();
        CraftGesture g = gestures.get(gestures.size() - 1);
        return java.util.Optional.of(stagesOf(top.positions(), g.handle(), g.pull(), steps));
    }

    /**
     * The stages of a pull of {@code handle} by {@code pull} (mesh units) from {@code positions} in
     * every mode, for teaching; the session's face is not changed.
     */
    public PullStages stagesOf(double[] positions, PullHandle handle, double[] pull, int steps) {
        if (refinement != null) throw new IllegalStateException("the stages of a pull are shown on the unrefined face only");
        return PullStages.of(face, positions, handle, pull, steps, options, norms, rectifier);
    }

    /** The crafted face's state, to save ({@link CraftStateIO}). */
    public CraftState state() {
        return new CraftState(positions(), gestures);
    }

    /** Loads a saved state (undoable); its positions must fit the face. */
    public void restore(CraftState s) {
        if (drag != null) throw new IllegalStateException("end the pull first");
        if (s.positions().length != standard.length) throw new IllegalArgumentException("the saved face has " + s.positions().length / 3
                + " vertices, this face " + standard.length / 3);
        undo.push(new Snapshot(positions(), List.copyOf(gestures)));
        redo.clear();
        apply(new Snapshot(s.positions(), s.gestures()));
    }

    private void apply(Snapshot s) {
        gestures = new ArrayList<>(s.gestures());
        show(s.positions());
    }

    private void show(double[] p) {
        System.arraycopy(p, 0, face.mesh().positions(), 0, p.length);
        face.mesh().markPositionsChanged();
    }
}
