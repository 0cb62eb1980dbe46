package org.facefit.paint;

import boofcv.alg.filter.blur.BlurImageOps;
import boofcv.struct.image.GrayF32;
import boofcv.struct.image.Planar;
import java.util.List;

/**
 * Multi-band (Laplacian pyramid) blending of overlapping layers (Burt and Adelson 1983), used to join the
 * per-component analogies (crafting paper §4) without seams: each layer's Laplacian pyramid is mixed with the
 * Gaussian pyramid of its weight, so low frequencies blend over wide bands and fine detail over narrow ones.
 */
public final class LaplacianBlend {
    private static final int RADIUS = 2;

    private LaplacianBlend() {
    }

    /**
     * Blends RGB layers by their weights (≥ 0, the layers' size); where all weights are 0 the result is 0.
     *
     * @param levels pyramid levels (clamped so the coarsest side stays ≥ 2)
     */
    public static Planar<GrayF32> blend(List<Planar<GrayF32>> layers, List<GrayF32> weights, int levels) {
        if (layers.isEmpty() || layers.size() != weights.size()) {
            throw new IllegalArgumentException("need as many weights as layers, got " + layers.size() + " and "
                    + weights.size());
        }
        int w = layers.get(0).width;
        int h = layers.get(0).height;
        int n = Pyramid.levelsFor(levels, 2, w, h);
        Planar<GrayF32> out = new Planar<>(GrayF32.class, w, h, 3);
        GrayF32[] wsum = Pyramid.gaussian(new GrayF32(w, h), n);
        GrayF32[][] acc = new GrayF32[3][];
        for (int c = 0; c < 3; c++) acc[c] = Pyramid.gaussian(new GrayF32(w, h), n);
        for (int k = 0; k < layers.size(); k++) {
            GrayF32[] g = Pyramid.gaussian(weights.get(k), n);
            for (int l = 0; l < n; l++) add(wsum[l], g[l], null);
            for (int c = 0; c < 3; c++) {
                GrayF32[] lap = laplacian(layers.get(k).getBand(c), n);
                for (int l = 0; l < n; l++) add(acc[c][l], lap[l], g[l]);
            }
        }
        for (int c = 0; c < 3; c++) {
            for (int l = 0; l < n; l++) {
                for (int i = 0; i < acc[c][l].data.length; i++) {
                    float s = wsum[l].data[i];
                    acc[c][l].data[i] = s > 1e-6f ? acc[c][l].data[i] / s : 0;
                }
            }
            GrayF32 img = acc[c][n - 1];
            for (int l = n - 2; l >= 0; l--) {
                GrayF32 up = expand(img, acc[c][l].width, acc[c][l].height);
                for (int i = 0; i < up.data.length; i++) up.data[i] += acc[c][l].data[i];
                img = up;
            }
            out.getBand(c).setTo(img);
        }
        return out;
    }

    /** Laplacian pyramid: differences of Gaussian levels, the coarsest level kept as is. */
    static GrayF32[] laplacian(GrayF32 img, int levels) {
        GrayF32[] g = Pyramid.gaussian(img, levels);
        GrayF32[] out = new GrayF32[levels];
        for (int l = 0; l < levels - 1; l++) {
            GrayF32 up = expand(g[l + 1], g[l].width, g[l].height);
            GrayF32 d = new GrayF32(g[l].width, g[l].height);
            for (int i = 0; i < d.data.length; i++) d.data[i] = g[l].data[i] - up.data[i];
            out[l] = d;
        }
        out[levels - 1] = g[levels - 1];
        return out;
    }

    /** Doubles a level to {@code w × h}: zero-insertion upsampling followed by the pyramid's Gaussian, ×4. */
    static GrayF32 expand(GrayF32 img, int w, int h) {
        GrayF32 up = new GrayF32(w, h);
        for (int y = 0; y < h; y += 2) {
            for (int x = 0; x < w; x += 2) up.data[y * w + x] = 4 * img.data[(y / 2) * img.width + x / 2];
        }
        GrayF32 blurred = BlurImageOps.gaussian(up, null, Pyramid.SIGMA, RADIUS, null);
        return blurred;
    }

    private static void add(GrayF32 acc, GrayF32 v, GrayF32 weight) {
        for (int i = 0; i < acc.data.length; i++) acc.data[i] += weight == null ? v.data[i] : v.data[i] * weight.data[i];
    }
}
