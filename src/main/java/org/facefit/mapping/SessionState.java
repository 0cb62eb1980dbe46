package org.facefit.mapping;

/**
 * Where a {@link MappingSession} is in its lifecycle. The stages' own caches keep their own
 * validity beside it: the rest of the head may be pending after a border texture-point move
 * ({@link FaceMap}), and the untangled map may be stale or absent ({@link UntangleStage}).
 *
 * <p>Legal transitions (any other call leaves the state as it is):
 * <pre>
 *  EMPTY ──precompute──▶ PRECOMPUTED ──solve, moveTexturePoint──▶ MAPPED
 *  MAPPED ──template drag step──▶ DRAG_WINDOW | DRAG_GLOBAL
 *  DRAG_WINDOW, DRAG_GLOBAL ──drag step──▶ DRAG_WINDOW | DRAG_GLOBAL
 *  DRAG_WINDOW, DRAG_GLOBAL ──endDrag──▶ MAPPED
 *  any ──precompute──▶ PRECOMPUTED   (a drag under way ends without its refactorization)
 *  any ──variant, ordering──▶ EMPTY
 *  any ──mesh-point or correspondence edit──▶ EMPTY ──precompute, solve──▶ MAPPED (at once)
 * </pre>
 * A drag step is preceded by {@code precompute} and {@code solve} when the state is EMPTY or
 * PRECOMPUTED; {@code solve} and {@code moveTexturePoint} in a drag state keep it.
 */
public enum SessionState {
    /** Nothing precomputed, or an option or edit invalidated it; the next read precomputes. */
    EMPTY,
    /** Contours, region, flattening, M and the rest-of-head factorization are current; nothing mapped yet. */
    PRECOMPUTED,
    /** The linear map (and, when on, the untangle stage) follows the current controls and mesh exactly. */
    MAPPED,
    /**
     * A template drag is under way and its last step re-flattened a window: the flattening is the
     * window's (outer ring held), not the exact global one, and rows of M are approximate.
     */
    DRAG_WINDOW,
    /**
     * A template drag is under way and its last step re-flattened globally: the flattening is exact
     * for the deformed mesh, rows of M that moved little are approximate.
     */
    DRAG_GLOBAL;

    /** Whether the precomputed stages are current. */
    public boolean precomputed() { return this != EMPTY; }

    /** Whether a linear map has been computed for the current precompute. */
    public boolean mapped() { return this == MAPPED || dragging(); }

    /** Whether a template drag step happened since the last end of a drag. */
    public boolean dragging() { return this == DRAG_WINDOW || this == DRAG_GLOBAL; }

    /** Whether the flattening is the exact global one of the current positions. */
    public boolean flatExact() { return this != DRAG_WINDOW; }
}
