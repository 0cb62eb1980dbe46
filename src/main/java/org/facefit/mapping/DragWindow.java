package org.facefit.mapping;

import org.facefit.param.LocalReflattener;
import org.facefit.param.Parameterizer;

/**
 * The re-flatten window of {@link MappingSession}'s template drags (FaceFit paper §4.4: drag →
 * deformation → re-parameterization): a {@link LocalReflattener} built and factored for one template
 * on one flattener, kept after the drag ends and reused by the next drag of the same template, plus
 * the template whose window failed in the current drag (it takes the global path until the drag
 * ends). Templates are identified by the session's own objects (compared by identity).
 */
final class DragWindow {
    private LocalReflattener reflattener;
    private Parameterizer builtOn;
    private Object template;
    private Object failed;
    private int[] vertices;
    private int lastUnknowns;
    private int builds;

    /** Whether the window of {@code template} on {@code flattener} is built. */
    boolean has(Object template, Parameterizer flattener) {
        return reflattener != null && this.template == template && builtOn == flattener;
    }

    /**
     * Builds and factors the window of a template (the "first step of a drag" cost): the moved
     * vertices grown by {@code margin} rings, iterated to {@code tolerance}.
     *
     * @throws IllegalArgumentException as {@link LocalReflattener#precompute} (then no window is kept)
     */
    void build(Object template, Parameterizer flattener, int[] movedVertices, int margin, double tolerance) {
        drop();
        LocalReflattener w = new LocalReflattener(flattener);
        w.tolerance(tolerance);
        w.precompute(movedVertices, margin);
        reflattener = w;
        this.template = template;
        builtOn = flattener;
        vertices = w.windowVertices();
        lastUnknowns = w.windowUnknowns();
        builds++;
    }

    /** Forgets the window (the next drag builds a new one). */
    void drop() {
        reflattener = null;
        template = null;
    }

    /** The window failed for {@code template} (a vertex moved outside it): dropped, global path until {@link #clearFailure}. */
    void fail(Object template) {
        drop();
        failed = template;
    }

    /** Whether {@code template}'s window failed in the current drag. */
    boolean failed(Object template) { return failed == template; }

    /** The drag ended: a failed template may try a window again. */
    void clearFailure() { failed = null; }

    /** One drag step of the window: see {@link LocalReflattener#solve}. */
    void solve(double[] positions, double[] constrainedUV, double[] uv) {
        reflattener.solve(positions, constrainedUV, uv);
    }

    /** Mesh vertices the window writes, sorted (the same array every call, for keyed caches). */
    int[] vertices() { return vertices; }

    /** Unknowns of the last window built (0 before the first). */
    int lastUnknowns() { return lastUnknowns; }

    /** How many windows were built and factored. */
    int builds() { return builds; }

    /** How the last step solved the window, or null without a window. */
    LocalReflattener.StepStats lastStep() { return reflattener == null ? null : reflattener.lastStep(); }
}
