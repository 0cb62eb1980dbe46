package org.facefit.ui.craft;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.facefit.craft.CraftFace;
import org.facefit.facespace.ContourCurve;
import org.facefit.render.OverlayPoint;
import org.facefit.render.Polyline;

/**
 * What Craft mode draws over the face: the eight contour curves as lines, a handle disc on every
 * point of their chains (the grabbable points; the one under the mouse or pulled in yellow) and the
 * landmarks of measurements beyond ±2 SD in red.
 */
final class CraftOverlays {
    static final float LINE_PIXELS = 2.5f;
    static final float HANDLE_PIXELS = 6f;
    static final int HANDLE_RGB = 0x1E6FD9, ACTIVE_RGB = 0xFFD21F, OUT_OF_NORM_RGB = 0xE8262B;
    /** One colour per curve, in the order of {@link ContourCurve}. */
    private static final int[] CURVE_RGB = {0x2E9BFF, 0x2E9BFF, 0x8A5A2B, 0x8A5A2B, 0x19B36B, 0xD9477A, 0xD9477A, 0xF29A1D};

    private CraftOverlays() {
    }

    static List<Polyline> curves(CraftFace face) {
        double[] p = face.mesh().positions();
        List<Polyline> out = new ArrayList<>();
        for (ContourCurve c : ContourCurve.values()) {
            int[] chain = face.curve(c);
            double[] xyz = new double[3 * chain.length];
            for (int i = 0; i < chain.length; i++) System.arraycopy(p, 3 * chain[i], xyz, 3 * i, 3);
            out.add(new Polyline(xyz, CURVE_RGB[c.ordinal()], LINE_PIXELS, c.closed(), false));
        }
        return out;
    }

    /**
     * The handle discs and the out-of-norm landmark marks.
     *
     * @param active     the vertex under the mouse or being pulled, or -1
     * @param outOfNorm  vertices of landmarks in measurements or proportions beyond ±2 SD
     */
    static List<OverlayPoint> points(CraftFace face, int active, Set<Integer> outOfNorm) {
        double[] p = face.mesh().positions();
        List<OverlayPoint> out = new ArrayList<>();
        for (ContourCurve c : ContourCurve.values()) {
            for (int v : face.curve(c)) {
                if (v != active && !outOfNorm.contains(v)) out.add(new OverlayPoint(p[3 * v], p[3 * v + 1], p[3 * v + 2], HANDLE_RGB));
            }
        }
        for (int v : outOfNorm) if (v != active) out.add(new OverlayPoint(p[3 * v], p[3 * v + 1], p[3 * v + 2], OUT_OF_NORM_RGB));
        if (active >= 0) out.add(new OverlayPoint(p[3 * active], p[3 * active + 1], p[3 * active + 2], ACTIVE_RGB));
        return out;
    }
}
