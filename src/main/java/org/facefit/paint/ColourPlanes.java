package org.facefit.paint;

import boofcv.alg.color.ColorYuv;
import boofcv.struct.image.GrayF32;
import boofcv.struct.image.InterleavedU8;
import boofcv.struct.image.Planar;

/**
 * Conversions between the core's RGBA images and the float planes the analogy works on: RGB in 0–255 and the
 * YIQ/YUV luminance Y = 0.299 R + 0.587 G + 0.114 B (Hertzmann et al. 2001, §3.4).
 */
public final class ColourPlanes {
    private ColourPlanes() {
    }

    /** The R, G, B bands of {@code img} (at least three bands) as float planes. */
    public static Planar<GrayF32> rgb(InterleavedU8 img) {
        if (img.numBands < 3) throw new IllegalArgumentException("need an RGB image, got " + img.numBands + " bands");
        Planar<GrayF32> out = new Planar<>(GrayF32.class, img.width, img.height, 3);
        for (int y = 0; y < img.height; y++) {
            int in = img.startIndex + y * img.stride;
            int o = y * img.width;
            for (int x = 0; x < img.width; x++, in += img.numBands, o++) {
                for (int b = 0; b < 3; b++) out.getBand(b).data[o] = img.data[in + b] & 0xFF;
            }
        }
        return out;
    }

    /** The luminance Y of RGB planes, via BoofCV's YUV conversion. */
    public static GrayF32 luminance(Planar<GrayF32> rgb) {
        Planar<GrayF32> yuv = new Planar<>(GrayF32.class, rgb.width, rgb.height, 3);
        ColorYuv.rgbToYuv(rgb, yuv);
        return yuv.getBand(0).clone();
    }

    /** Opaque RGBA image from RGB planes, rounded and clamped to 0–255. */
    public static InterleavedU8 toRgba(Planar<GrayF32> rgb) {
        InterleavedU8 out = new InterleavedU8(rgb.width, rgb.height, 4);
        for (int y = 0; y < rgb.height; y++) {
            for (int x = 0; x < rgb.width; x++) {
                int o = out.startIndex + y * out.stride + x * 4;
                int i = y * rgb.width + x;
                for (int b = 0; b < 3; b++) out.data[o + b] = (byte) clamp(rgb.getBand(b).data[i]);
                out.data[o + 3] = (byte) 0xFF;
            }
        }
        return out;
    }

    static int clamp(float v) {
        int r = Math.round(v);
        return r < 0 ? 0 : Math.min(255, r);
    }
}
