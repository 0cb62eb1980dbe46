package org.facefit.craft;

import java.util.Objects;
import org.facefit.facespace.ContourCurve;

/**
 * What the user grabs: a point of one of the eight contour curves (§3.1) or, for pulling anywhere,
 * one vertex of the surface.
 *
 * @param curve      the curve, or null for pulling anywhere
 * @param curveIndex the position in the curve's vertex chain ({@link org.facefit.facespace.ReferenceModel#curve}),
 *                   −1 for pulling anywhere
 * @param vertex     the grabbed mesh vertex (the chain's vertex at {@code curveIndex} for a curve)
 */
public record PullHandle(ContourCurve curve, int curveIndex, int vertex) {
    /** A curve point. */
    public static PullHandle curvePoint(ContourCurve curve, int curveIndex, int vertex) {
        return new PullHandle(Objects.requireNonNull(curve, "curve"), curveIndex, vertex);
    }

    /** Pulling anywhere: one vertex. */
    public static PullHandle anywhere(int vertex) {
        return new PullHandle(null, -1, vertex);
    }

    /** Whether this is a curve point (else pulling anywhere). */
    public boolean onCurve() { return curve != null; }

    @Override
    public String toString() {
        return onCurve() ? curve + "[" + curveIndex + "] (vertex " + vertex + ")" : "vertex " + vertex;
    }
}
