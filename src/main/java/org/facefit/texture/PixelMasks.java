package org.facefit.texture;

/** Operations on W·H pixel masks (row-major, top first) shared by the fills. */
final class PixelMasks {
    private PixelMasks() {
    }

    /**
     * {@code mask} grown by {@code r} pixels (8-neighbourhood: Chebyshev distance ≤ r, measured through
     * unblocked pixels); with {@code blocked} non-null the growth does not enter blocked pixels (the seeds
     * stay). Breadth-first from the seeds, so the cost is that of the pixels reached, not of the image.
     */
    static boolean[] dilate(boolean[] mask, int w, int h, int r, boolean[] blocked) {
        boolean[] out = mask.clone();
        if (r <= 0) return out;
        int[] queue = new int[mask.length];
        int head = 0, tail = 0;
        for (int i = 0; i < mask.length; i++) if (mask[i]) queue[tail++] = i;
        for (int step = 0; step < r && head < tail; step++) {
            int end = tail;
            for (; head < end; head++) {
                int i = queue[head], x = i % w, y = i / w;
                for (int dy = -1; dy <= 1; dy++) {
                    int yy = y + dy;
                    if (yy < 0 || yy >= h) continue;
                    for (int dx = -1; dx <= 1; dx++) {
                        int xx = x + dx;
                        if (xx < 0 || xx >= w) continue;
                        int k = yy * w + xx;
                        if (out[k] || (blocked != null && blocked[k])) continue;
                        out[k] = true;
                        queue[tail++] = k;
                    }
                }
            }
        }
        return out;
    }
}
