package org.facefit.landmarks;

/**
 * The 896 SSD anchor centres of MediaPipe's short-range face detector over its 128 × 128 input:
 * strides 8, 16, 16, 16 (layers of equal stride share one grid), two anchors per cell of the
 * 16 × 16 grid and six per cell of the 8 × 8 grid, centres at cell centres, fixed anchor size 1.
 * Coordinates are normalised to [0, 1] of the input.
 */
final class SsdAnchors {
    static final int COUNT = 896;
    private static final int[] STRIDES = {8, 16, 16, 16};
    /** Anchors each layer adds per cell: one aspect ratio plus the interpolated scale. */
    private static final int PER_LAYER = 2;

    private SsdAnchors() {
    }

    /** x, y of each anchor centre, interleaved (length 2 × 896). */
    static double[] centres(int inputSize) {
        double[] out = new double[2 * COUNT];
        int n = 0;
        int layer = 0;
        while (layer < STRIDES.length) {
            int stride = STRIDES[layer];
            int perCell = 0;
            while (layer < STRIDES.length && STRIDES[layer] == stride) {
                perCell += PER_LAYER;
                layer++;
            }
            int cells = (int) Math.ceil((double) inputSize / stride);
            for (int y = 0; y < cells; y++) {
                for (int x = 0; x < cells; x++) {
                    for (int a = 0; a < perCell; a++) {
                        out[n++] = (x + 0.5) / cells;
                        out[n++] = (y + 0.5) / cells;
                    }
                }
            }
        }
        if (n != out.length) throw new IllegalStateException(n / 2 + " anchors");
        return out;
    }
}
