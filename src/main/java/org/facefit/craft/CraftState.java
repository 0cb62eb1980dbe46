package org.facefit.craft;

import java.util.List;

/**
 * A crafted face as saved: the vertex positions (authoritative) and the gestures that made them
 * (a record for the user, and for replaying with another face space).
 */
public record CraftState(double[] positions, List<CraftGesture> gestures) {
    public CraftState {
        positions = positions.clone();
        gestures = List.copyOf(gestures);
    }

    @Override
    public double[] positions() { return positions.clone(); }
}
