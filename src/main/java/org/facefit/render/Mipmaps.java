package org.facefit.render;

/**
 * The mipmap chain of an ARGB image made on the CPU: each level halves the one above (sides rounded
 * down, at least 1, as OpenGL sizes levels) and each pixel is the mean of the 2 × 2 pixels it covers
 * (the last row or column repeated where an odd side leaves one over), channel by channel, rounded.
 * On a software OpenGL (Mesa llvmpipe) {@code glGenerateMipmap} compiles blit shaders the first time
 * and was the largest part of the first frame (docs/benchmarks/ui.md); this takes a few milliseconds
 * for a 512² texture.
 */
final class Mipmaps {
    private Mipmaps() {
    }

    /** Side of the level below one of side {@code n}. */
    static int half(int n) {
        return Math.max(1, n / 2);
    }

    /** The level below {@code argb} ({@code w × h}, row-major): {@link #half}(w) × {@link #half}(h) pixels. */
    static int[] halve(int[] argb, int w, int h) {
        int nw = half(w), nh = half(h);
        int[] out = new int[nw * nh];
        for (int y = 0; y < nh; y++) {
            int r0 = Math.min(h - 1, 2 * y) * w, r1 = Math.min(h - 1, 2 * y + 1) * w;
            for (int x = 0; x < nw; x++) {
                int c0 = Math.min(w - 1, 2 * x), c1 = Math.min(w - 1, 2 * x + 1);
                out[y * nw + x] = mean(argb[r0 + c0], argb[r0 + c1], argb[r1 + c0], argb[r1 + c1]);
            }
        }
        return out;
    }

    /** Channel-wise mean of four ARGB pixels, rounded half up. */
    static int mean(int a, int b, int c, int d) {
        int out = 0;
        for (int shift = 0; shift < 32; shift += 8) {
            int s = (a >>> shift & 255) + (b >>> shift & 255) + (c >>> shift & 255) + (d >>> shift & 255);
            out |= (s + 2) / 4 << shift;
        }
        return out;
    }
}
