package org.facefit.craft;

/**
 * One finished pull: what was grabbed, the mode, and the total displacement of the grabbed point
 * (mesh units). Replaying the gestures in order from the standard face with the same options,
 * norms and face space gives the crafted face again.
 */
public record CraftGesture(PullHandle handle, PullMode mode, double[] pull) {
    public CraftGesture {
        pull = pull.clone();
    }

    @Override
    public double[] pull() { return pull.clone(); }
}
