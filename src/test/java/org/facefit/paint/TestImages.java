package org.facefit.paint;

import boofcv.alg.filter.blur.BlurImageOps;
import boofcv.alg.filter.convolve.GConvolveImageOps;
import boofcv.struct.border.BorderType;
import boofcv.struct.convolve.Kernel2D_F32;
import boofcv.struct.image.GrayF32;
import boofcv.struct.image.InterleavedU8;
import boofcv.struct.image.Planar;
import java.util.Random;

/** Generated test images and the known filters the analogy has to learn. */
final class TestImages {
    private TestImages() {
    }

    /** A seeded texture: random blobs of colour over smooth sinusoid stripes, so it has structure at all scales. */
    static InterleavedU8 texture(int w, int h, long seed) {
        Random r = new Random(seed);
        Planar<GrayF32> rgb = new Planar<>(GrayF32.class, w, h, 3);
        double[] fx = new double[4];
        double[] fy = new double[4];
        double[] ph = new double[4];
        for (int k = 0; k < 4; k++) {
            fx[k] = (r.nextDouble() - 0.5) * 0.6;
            fy[k] = (r.nextDouble() - 0.5) * 0.6;
            ph[k] = r.nextDouble() * 6.28;
        }
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double v = 0;
                for (int k = 0; k < 4; k++) v += Math.sin(fx[k] * x + fy[k] * y + ph[k]);
                float base = (float) (128 + 28 * v);
                rgb.getBand(0).set(x, y, base * 1.05f);
                rgb.getBand(1).set(x, y, base * 0.9f);
                rgb.getBand(2).set(x, y, base * 0.8f);
            }
        }
        int blobs = w * h / 150;
        for (int i = 0; i < blobs; i++) {
            int cx = r.nextInt(w);
            int cy = r.nextInt(h);
            int rad = 1 + r.nextInt(4);
            float dark = r.nextBoolean() ? -70 : 70;
            for (int y = Math.max(0, cy - rad); y < Math.min(h, cy + rad + 1); y++) {
                for (int x = Math.max(0, cx - rad); x < Math.min(w, cx + rad + 1); x++) {
                    if ((x - cx) * (x - cx) + (y - cy) * (y - cy) > rad * rad) continue;
                    for (int b = 0; b < 3; b++) rgb.getBand(b).set(x, y, rgb.getBand(b).get(x, y) + dark);
                }
            }
        }
        return ColourPlanes.toRgba(rgb);
    }

    /** The left ({@code right} false) or right half of one 2w × h {@link #texture}: same statistics, other content. */
    static InterleavedU8 half(int w, int h, long seed, boolean right) {
        InterleavedU8 t = texture(2 * w, h, seed);
        InterleavedU8 out = new InterleavedU8(w, h, 4);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                for (int c = 0; c < 4; c++) out.setBand(x, y, c, (byte) t.getBand(x + (right ? w : 0), y, c));
            }
        }
        return out;
    }

    /** Gaussian blur, σ = 2 px. */
    static InterleavedU8 blur(InterleavedU8 img) {
        Planar<GrayF32> rgb = ColourPlanes.rgb(img);
        Planar<GrayF32> out = rgb.createSameShape();
        for (int b = 0; b < 3; b++) BlurImageOps.gaussian(rgb.getBand(b), out.getBand(b), 2.0, 6, null);
        return ColourPlanes.toRgba(out);
    }

    /** Colour shift: R + 40, B − 40, G × 0.8. */
    static InterleavedU8 colourShift(InterleavedU8 img) {
        Planar<GrayF32> rgb = ColourPlanes.rgb(img);
        for (int i = 0; i < rgb.width * rgb.height; i++) {
            rgb.getBand(0).data[i] += 40;
            rgb.getBand(1).data[i] *= 0.8f;
            rgb.getBand(2).data[i] -= 40;
        }
        return ColourPlanes.toRgba(rgb);
    }

    /** Emboss of the luminance: half a 3×3 diagonal difference, plus 128, grey output. */
    static InterleavedU8 emboss(InterleavedU8 img) {
        GrayF32 y = ColourPlanes.luminance(ColourPlanes.rgb(img));
        Kernel2D_F32 k = new Kernel2D_F32(3, new float[] {-2, -1, 0, -1, 1, 1, 0, 1, 2});
        GrayF32 e = y.createSameShape();
        GConvolveImageOps.convolve(k, y, e, BorderType.EXTENDED);
        Planar<GrayF32> out = new Planar<>(GrayF32.class, y.width, y.height, 3);
        for (int i = 0; i < e.data.length; i++) {
            float v = 0.5f * (e.data[i] - y.data[i]) + 128;
            for (int b = 0; b < 3; b++) out.getBand(b).data[i] = v;
        }
        return ColourPlanes.toRgba(out);
    }

    /** Peak signal-to-noise ratio over RGB, in dB, where {@code mask} (null: all) is set. */
    static double psnr(InterleavedU8 a, InterleavedU8 b) {
        double sum = 0;
        long n = 0;
        for (int y = 0; y < a.height; y++) {
            for (int x = 0; x < a.width; x++) {
                for (int c = 0; c < 3; c++) {
                    double d = a.getBand(x, y, c) - b.getBand(x, y, c);
                    sum += d * d;
                    n++;
                }
            }
        }
        double mse = sum / n;
        return 10 * Math.log10(255.0 * 255.0 / Math.max(mse, 1e-12));
    }
}
