package org.facefit.ui.teach.space;

import java.awt.Rectangle;

/**
 * An orthographic view of a head: a rotation about the vertical axis (front or right side), then a
 * uniform scale that fits chosen vertices into a screen rectangle, y up. Screen depth grows towards
 * the viewer.
 */
public final class FaceView {
    /** Which way the viewer looks at the head. */
    public enum Side {
        /** From the front (+z towards the viewer, x to the right). */
        FRONT,
        /** From the character's right: the face looks to the left of the picture. */
        RIGHT
    }

    private final Side side;
    private final double scale, ox, oy;
    private final Rectangle screen;

    private FaceView(Side side, double scale, double ox, double oy, Rectangle screen) {
        this.side = side;
        this.scale = scale;
        this.ox = ox;
        this.oy = oy;
        this.screen = screen;
    }

    /** The view that fits {@code vertices} of {@code pos} (#V by 3) into {@code r} with a margin. */
    public static FaceView fit(Side side, double[] pos, int[] vertices, Rectangle r, double margin) {
        double minU = Double.MAX_VALUE, maxU = -Double.MAX_VALUE, minV = Double.MAX_VALUE, maxV = -Double.MAX_VALUE;
        for (int v : vertices) {
            double u = u(side, pos, v), y = pos[3 * v + 1];
            minU = Math.min(minU, u);
            maxU = Math.max(maxU, u);
            minV = Math.min(minV, y);
            maxV = Math.max(maxV, y);
        }
        double w = Math.max(1e-12, maxU - minU), h = Math.max(1e-12, maxV - minV);
        double s = Math.min((r.width - 2 * margin) / w, (r.height - 2 * margin) / h);
        double ox = r.x + r.width / 2.0 - (minU + maxU) / 2 * s, oy = r.y + r.height / 2.0 + (minV + maxV) / 2 * s;
        return new FaceView(side, s, ox, oy, r);
    }

    /** The screen rectangle the view draws into. */
    public Rectangle screen() { return screen; }

    public double scale() { return scale; }

    /** Screen x of vertex v. */
    public double sx(double[] pos, int v) { return ox + u(side, pos, v) * scale; }

    /** Screen y of vertex v. */
    public double sy(double[] pos, int v) { return oy - pos[3 * v + 1] * scale; }

    /** Depth of vertex v, larger nearer the viewer. */
    public double depth(double[] pos, int v) {
        return side == Side.FRONT ? pos[3 * v + 2] : -pos[3 * v];
    }

    private static double u(Side side, double[] pos, int v) {
        return side == Side.FRONT ? pos[3 * v] : pos[3 * v + 2];
    }
}
