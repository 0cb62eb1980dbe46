package org.facefit.mapping;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.List;
import java.util.function.BooleanSupplier;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.param.untangle.Untangler;

/**
 * The session's last mapping stage: the linear map (face {@code UV = M·T}, rest of the head) made
 * fold-free by {@link Untangler} (Garanzha et al. 2021) over all triangles of the head, with every
 * mapping control vertex (feature points of any kind), every contour vertex (face border, mouth,
 * eyes: they stay on their texture contours) and the mesh's own boundary loops (neck, openings)
 * pinned. The linear UVs stay the session's state (rank-one texture-point updates, drag rows); this
 * keeps the untangled copy that is shown, written to the mesh and measured.
 *
 * <p>Lifecycle: {@link #pins} at every precompute; {@link #run} from the linear UVs (deterministic:
 * equal linear UVs give equal results); {@link #preview} while a texture point moves (the last
 * untangled map plus the change of the linear map, O(#V), no solve: nearly fold-free for small
 * moves; {@link #isStale()} until the next run); {@link #invalidate} when the linear map changes in
 * ways a preview cannot follow (drag steps: the linear map is shown until the drag ends).
 *
 * <p>Reuse: a run with the same pins whose linear UVs and mesh positions are within {@link #REUSE_UV} /
 * {@link #REUSE_POSITION} of one of the last {@link #HISTORY} runs (undo, redo, a drag back to where it
 * started) returns that run's result shifted by the difference of the linear maps, instead of solving
 * again: L-BFGS amplifies round-off (a 1e-15 change of the input moved the result by 0.2 px), so this
 * makes undo restore the UVs, and it costs O(#V).
 */
final class UntangleStage {
    /** Largest difference (UV units) of the linear map for which a previous result is reused. */
    static final double REUSE_UV = 1e-7;
    /** Largest difference (mesh units) of a vertex position for which a previous result is reused. */
    static final double REUSE_POSITION = 1e-9;
    /**
     * Rings (at the embedded head's resolution; more on subdivided heads) around the vertices a shape
     * change moved within which a warm start does not carry the previous offsets.
     */
    static final int SHAPE_CHANGE_RINGS = 8;
    /**
     * Rings (× the resolution factor) around the moved vertices whose free vertices the first
     * attempt after a shape change optimises, from the previous offsets carried everywhere.
     */
    static final int RELAX_RINGS = 2;
    /** Past runs kept for reuse. */
    static final int HISTORY = 4;

    private record Past(boolean[] pinned, double[] positions, double[] linear, double[] untangled, Untangler.Result result) {}

    private final ArrayDeque<Past> history = new ArrayDeque<>();
    private final Mesh mesh;
    private final MeshTopology topo;
    private boolean enabled = true;
    private boolean warm = true;
    private boolean[] pinned;
    private double[] untangled;
    private boolean stale;
    private Untangler.Result last;
    private BooleanSupplier stop = () -> false;
    private boolean stopped;

    UntangleStage(Mesh mesh, MeshTopology topo) {
        this.mesh = mesh;
        this.topo = topo;
    }

    /**
     * Runs consult {@code s} between optimiser steps and stop when it is true: the linear map is then
     * shown ({@link #present()} false, so the session's {@code settle} untangles again) and
     * {@link #stopped()} is true until the next run.
     */
    void stopWhen(BooleanSupplier s) { stop = s == null ? () -> false : s; }

    /** Whether the last {@link #run} was stopped before it finished. */
    boolean stopped() { return stopped; }

    void enabled(boolean on) {
        enabled = on;
        if (!on) invalidate();
    }

    boolean enabled() { return enabled; }

    /** Warm starts on (default): see {@link #run}. Off, every run untangles the linear map cold. */
    void warm(boolean on) { warm = on; }

    /** Pins the control vertices, the contour loops and the mesh's boundary loops. */
    void pins(int[] controlVertices, List<int[]> contours) {
        boolean[] p = new boolean[mesh.vertexCount()];
        for (int v : controlVertices) p[v] = true;
        for (int[] c : contours) for (int v : c) p[v] = true;
        for (int[] loop : topo.boundaryLoops()) for (int v : loop) p[v] = true;
        pinned = p;
        invalidate();
    }

    /**
     * Untangles the linear UVs on the current mesh positions. Warm (after any run — texture-point
     * moves, the first run after the pins changed: a correspondence added, deleted or undone):
     * from the previous result shifted by the change of the linear map, {@code linear + (U_prev −
     * L_prev)}, left as it is when already fold-free and else untangled locally. After a template
     * drag (the head's shape changed; the carried offsets leave slivers there) that start is relaxed
     * within {@link #RELAX_RINGS} rings of the moved vertices ({@link Untangler#relax}); if that is
     * not fold-free, the start is the linear map near the moved vertices. Cold (first run, or
     * when the warm starts do not end fold-free): from the linear map. Kept only if it has fewer
     * bad triangles than its start (else the linear map is shown). Deterministic for equal inputs and
     * equal history. Stopped early ({@link #stopWhen}): nothing is kept and the linear map is shown.
     */
    void run(double[] linear) {
        stopped = false;
        try {
            untangle(linear);
        } catch (Untangler.Stopped e) {
            invalidate();
            stopped = true;
        }
    }

    private void untangle(double[] linear) {
        if (!enabled || pinned == null) { invalidate(); return; }
        stale = false;
        double[] pos = mesh.positions();
        for (Past p : history) {
            boolean samePins = Arrays.equals(p.pinned, pinned);
            if (!samePins || maxDifference(p.positions, pos) > REUSE_POSITION || maxDifference(p.linear, linear) > REUSE_UV) continue;
            last = p.result;
            if (p.untangled == null) { untangled = null; return; }
            untangled = p.untangled.clone();
            for (int i = 0; i < linear.length; i++) untangled[i] += linear[i] - p.linear[i];
            return;
        }
        Untangler u = Untangler.precompute(pos, mesh.triangles(), pinned).stopWhen(stop);
        double[] out = null;
        Past prev = history.peekFirst(); // of any pins: the newest result is the best start
        boolean canWarm = warm && prev != null && prev.untangled != null && prev.linear.length == linear.length
                && prev.positions.length == pos.length;
        // warm start: the previous fold-free map carried by the change of the linear map; pinned
        // vertices take the linear map's values (untangled = linear there; after a pin change the
        // newly pinned ones are not yet)
        boolean[] moved = canWarm ? moved(prev.positions, pos) : null;
        if (moved != null) {
            // after a change of the head's shape (a template drag) the offsets are carried everywhere
            // and the energy is minimised near the moved vertices, where they leave slivers: a small
            // zone, fold-free or nearly from the start
            double[] relaxed = carried(prev, linear, null);
            last = u.relax(relaxed, moved, RELAX_RINGS);
            if (last.foldFree()) out = relaxed;
        }
        if (out == null && canWarm) {
            // else only vertices whose surroundings kept their shape are carried and the start is the
            // linear map near the moved ones (untangled cold, locally)
            double[] guess = carried(prev, linear, unchangedSurroundings(prev.positions, pos));
            Untangler.Result r = u.solve(guess);
            if (r.foldFree()) { out = guess; last = r; }
        }
        if (out == null) {
            out = linear.clone();
            last = u.solve(out);
        }
        untangled = last.badAfter() < last.badBefore() || last.badBefore() == 0 ? out : null;
        history.addFirst(new Past(pinned, pos.clone(), linear.clone(), untangled == null ? null : untangled.clone(), last));
        while (history.size() > HISTORY) history.removeLast();
    }

    /** {@code linear + (U_prev − L_prev)} at the unpinned vertices where {@code carry} is null or true. */
    private double[] carried(Past prev, double[] linear, boolean[] carry) {
        double[] guess = linear.clone();
        for (int v = 0; v < pinned.length; v++) {
            if (pinned[v] || carry != null && !carry[v]) continue;
            guess[2 * v] += prev.untangled[2 * v] - prev.linear[2 * v];
            guess[2 * v + 1] += prev.untangled[2 * v + 1] - prev.linear[2 * v + 1];
        }
        return guess;
    }

    /** The vertices that moved by more than {@link #REUSE_POSITION}; null when none did. */
    private static boolean[] moved(double[] before, double[] after) {
        int n = before.length / 3;
        boolean[] m = new boolean[n];
        boolean any = false;
        for (int v = 0; v < n; v++) {
            for (int k = 0; k < 3 && !m[v]; k++) m[v] = Math.abs(before[3 * v + k] - after[3 * v + k]) > REUSE_POSITION;
            any |= m[v];
        }
        return any ? m : null;
    }

    /**
     * Vertices farther than {@link #SHAPE_CHANGE_RINGS} rings from every vertex that moved by more
     * than {@link #REUSE_POSITION} between {@code before} and {@code after} (all of them when none moved).
     */
    private boolean[] unchangedSurroundings(double[] before, double[] after) {
        int n = before.length / 3;
        boolean[] carry = new boolean[n];
        Arrays.fill(carry, true);
        int[] front = new int[n];
        int size = 0;
        for (int v = 0; v < n; v++) {
            for (int k = 0; k < 3; k++) {
                if (Math.abs(before[3 * v + k] - after[3 * v + k]) > REUSE_POSITION) {
                    carry[v] = false;
                    front[size++] = v;
                    break;
                }
            }
        }
        int rings = SHAPE_CHANGE_RINGS * Math.max(1, resolutionFactor());
        for (int r = 0; r < rings && size > 0; r++) {
            int[] next = new int[n];
            int m = 0;
            for (int i = 0; i < size; i++) {
                int v = front[i];
                for (int k = 0; k < topo.degree(v); k++) {
                    int w = topo.neighbor(v, k);
                    if (carry[w]) { carry[w] = false; next[m++] = w; }
                }
            }
            front = next;
            size = m;
        }
        return carry;
    }

    /** Rings per mesh resolution step, as {@link Untangler#resolutionFactor}: the embedded head's edge length is 1. */
    private int resolutionFactor() {
        return (int) Math.max(1, Math.round(Math.sqrt(mesh.triangleCount() / (double) Untangler.REFERENCE_TRIANGLES)));
    }

    private static double maxDifference(double[] a, double[] b) {
        if (a.length != b.length) return Double.POSITIVE_INFINITY;
        double m = 0;
        for (int i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
        return m;
    }

    /** The untangled map follows a change of the linear map from {@code before} to {@code after}. */
    void preview(double[] before, double[] after) {
        if (untangled == null) return;
        for (int i = 0; i < untangled.length; i++) untangled[i] += after[i] - before[i];
        stale = true;
    }

    void invalidate() {
        untangled = null;
        stale = false;
    }

    /** Whether {@link #preview} changed the map since the last {@link #run}. */
    boolean isStale() { return stale; }

    /** Whether an untangled (or previewed) map is current. */
    boolean present() { return untangled != null; }

    /** The UVs to show: the untangled ones when present, else {@code linear}. */
    double[] shown(double[] linear) { return untangled != null ? untangled : linear; }

    /** What the last {@link #run} did (null before the first). */
    Untangler.Result lastResult() { return last; }
}
