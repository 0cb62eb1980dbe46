package org.facefit.render;

/**
 * The surface already in a framebuffer that keeps its pixels between frames (an offscreen target
 * nothing else draws into): what it was drawn from ({@link SurfaceKey}), so that a frame with an equal
 * key draws no surface, and the counts of surfaces drawn and kept (tests and measurements).
 */
final class KeptSurface {
    private SurfaceKey last;
    private int draws;
    private int reuses;

    /**
     * Whether the framebuffer named by {@code key}'s target already holds its surface (target 0 never
     * does); if not, {@code key} is what the caller draws now.
     */
    boolean keep(SurfaceKey key) {
        if (key.target() != 0 && key.equals(last)) {
            reuses++;
            return true;
        }
        last = key;
        draws++;
        return false;
    }

    /** Makes the next frame draw its surface even if nothing changed. */
    void forget() { last = null; }

    int draws() { return draws; }

    int reuses() { return reuses; }
}
