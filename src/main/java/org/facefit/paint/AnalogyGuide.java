package org.facefit.paint;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayU8;

/**
 * A position guide for an image analogy: two planes of A and two of B giving each pixel a place in one common frame
 * (for the face painting, the photo's pixel coordinates; for the texture, where {@link FaceWarp} puts the texel in
 * the photo). They join the feature vector as two more entries, {@code weight} × the coordinates, so a match far from
 * the pixel's analogous place costs weight² × (distance)² — the guidance channels of "texture by numbers"
 * (Hertzmann et al. 2001, §4, "texture-by-numbers") with positions for numbers. The pyramid levels keep the coordinates in the finest
 * level's units, so the pull is stronger at the coarse levels, where the layout is decided.
 * <p>
 * Where B's positions are packed closer than one coordinate unit per pixel — the target stretches the example, as
 * the scalp and the jaw stretch the photo's forehead and chin — a copied run of A′ (coherence, §3.2) leaves its
 * analogous place by 1 − c coordinate units per pixel, c = √|det J| the local scale of B's positions; a strict guide
 * then breaks every run after a pixel or two and sends the next one back to the same place, tiling one small
 * patch. There the guide has {@code slack}: a match within s = slack · (1 − min(1, c)) of the place costs nothing
 * and one farther costs weight² (distance − s)², and the approximate search looks at a seeded random point within s
 * of the place, so copies spread over the example pixels around it. Where c ≥ 1 the guide is strict as before.
 *
 * @param ax     A's first coordinate, the size of A
 * @param ay     A's second coordinate
 * @param bx     B's first coordinate, the size of B
 * @param by     B's second coordinate
 * @param weight feature units per coordinate unit
 * @param slack  coordinate units of free play where B's positions collapse to a point (c = 0); 0 for a strict guide
 */
public record AnalogyGuide(GrayF32 ax, GrayF32 ay, GrayF32 bx, GrayF32 by, double weight, double slack) {
    /** A strict guide (no slack). */
    public AnalogyGuide(GrayF32 ax, GrayF32 ay, GrayF32 bx, GrayF32 by, double weight) {
        this(ax, ay, bx, by, weight, 0);
    }

    public AnalogyGuide {
        if (ax.width != ay.width || ax.height != ay.height || bx.width != by.width || bx.height != by.height) {
            throw new IllegalArgumentException("guide planes of one image must have one size");
        }
        if (!(weight >= 0)) throw new IllegalArgumentException("guide weight must be >= 0, got " + weight);
        if (!(slack >= 0)) throw new IllegalArgumentException("guide slack must be >= 0, got " + slack);
    }

    /**
     * The guide with B's positions that fall outside {@code sourceMask} (A's pixels that may be copied) mirrored
     * back into it across the mask's nearest pixel, or put on that pixel when the mirror image is outside too: a
     * texel whose analogous place the component does not cover looks at the component's pixels nearest that place,
     * continuing its texture mirrored instead of repeating its edge.
     */
    AnalogyGuide foldedInto(GrayU8 sourceMask) {
        int w = sourceMask.width, h = sourceMask.height;
        int[] near = nearest(sourceMask);
        GrayF32 fx = bx.clone(), fy = by.clone();
        for (int i = 0; i < fx.data.length; i++) {
            double x = fx.data[i], y = fy.data[i];
            int px = clamp((int) Math.floor(x), w), py = clamp((int) Math.floor(y), h);
            int p = py * w + px;
            if (sourceMask.data[p] != 0 && px == (int) Math.floor(x) && py == (int) Math.floor(y)) continue;
            int n = near[p];
            if (n < 0) continue;
            double nx = n % w + 0.5, ny = n / w + 0.5, rx = 2 * nx - x, ry = 2 * ny - y;
            int qx = (int) Math.floor(rx), qy = (int) Math.floor(ry);
            boolean inside = qx >= 0 && qy >= 0 && qx < w && qy < h && sourceMask.data[qy * w + qx] != 0;
            fx.data[i] = (float) (inside ? rx : nx);
            fy.data[i] = (float) (inside ? ry : ny);
        }
        return new AnalogyGuide(ax, ay, fx, fy, weight, slack);
    }

    /** Per pixel the index of a nearby set pixel of the mask (8-neighbour propagation of nearest seeds), -1 if none. */
    static int[] nearest(GrayU8 mask) {
        int w = mask.width, h = mask.height;
        int[] near = new int[w * h];
        java.util.Arrays.fill(near, -1);
        java.util.ArrayDeque<Integer> queue = new java.util.ArrayDeque<>();
        for (int i = 0; i < near.length; i++) {
            if (mask.data[i] != 0) {
                near[i] = i;
                queue.add(i);
            }
        }
        while (!queue.isEmpty()) {
            int i = queue.poll(), x = i % w, y = i / w, s = near[i];
            for (int dy = -1; dy <= 1; dy++) {
                for (int dx = -1; dx <= 1; dx++) {
                    int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    int j = ny * w + nx;
                    if (near[j] < 0) {
                        near[j] = s;
                        queue.add(j);
                    } else if (mask.data[j] == 0 && dist2(j, s, w) < dist2(j, near[j], w)) {
                        near[j] = s;
                    }
                }
            }
        }
        return near;
    }

    private static long dist2(int a, int b, int w) {
        long dx = a % w - b % w, dy = a / w - b / w;
        return dx * dx + dy * dy;
    }

    private static int clamp(int v, int n) {
        return v < 0 ? 0 : (v >= n ? n - 1 : v);
    }

    /** Each plane cropped to its image's box (A's to {@code a}, B's to {@code b}). */
    AnalogyGuide crop(MaskOps.Box a, MaskOps.Box b) {
        return new AnalogyGuide(crop(ax, a), crop(ay, a), crop(bx, b), crop(by, b), weight, slack);
    }

    private static GrayF32 crop(GrayF32 g, MaskOps.Box box) {
        GrayF32 out = new GrayF32(box.width(), box.height());
        for (int y = 0; y < box.height(); y++) {
            System.arraycopy(g.data, (box.y0() + y) * g.width + box.x0(), out.data, y * box.width(), box.width());
        }
        return out;
    }

    /**
     * Per pixel of one pyramid level of B the slack radius (coordinate units): slack · (1 − min(1, c)) with c the
     * square root of |det| of the positions' Jacobian per finest-level pixel (central differences, one-sided at the
     * border; a level-l pixel spans 2^l finest ones).
     */
    static float[] slackOf(GrayF32 x, GrayF32 y, int level, double slack) {
        int w = x.width, h = x.height;
        float[] out = new float[w * h];
        if (slack <= 0) return out;
        double span = 1 << level;
        for (int j = 0; j < h; j++) {
            int j0 = Math.max(0, j - 1), j1 = Math.min(h - 1, j + 1);
            for (int i = 0; i < w; i++) {
                int i0 = Math.max(0, i - 1), i1 = Math.min(w - 1, i + 1);
                double sx = Math.max(1, i1 - i0) * span, sy = Math.max(1, j1 - j0) * span;
                double xu = (x.data[j * w + i1] - x.data[j * w + i0]) / sx, yu = (y.data[j * w + i1] - y.data[j * w + i0]) / sx;
                double xv = (x.data[j1 * w + i] - x.data[j0 * w + i]) / sy, yv = (y.data[j1 * w + i] - y.data[j0 * w + i]) / sy;
                double c = Math.sqrt(Math.abs(xu * yv - xv * yu));
                out[j * w + i] = (float) (slack * (1 - Math.min(1, c)));
            }
        }
        return out;
    }

    /** Planes of pixel coordinates x + 0.5 and y + 0.5 of a w × h image. */
    static GrayF32[] coordinates(int w, int h) {
        GrayF32 x = new GrayF32(w, h), y = new GrayF32(w, h);
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                x.data[j * w + i] = i + 0.5f;
                y.data[j * w + i] = j + 0.5f;
            }
        }
        return new GrayF32[] {x, y};
    }
}
