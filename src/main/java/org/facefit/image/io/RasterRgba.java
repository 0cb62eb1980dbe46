package org.facefit.image.io;

import boofcv.struct.image.InterleavedU8;
import java.awt.image.BufferedImage;
import java.awt.image.ColorModel;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBuffer;
import java.awt.image.DataBufferByte;
import java.awt.image.PixelInterleavedSampleModel;
import java.awt.image.Raster;
import java.awt.image.WritableRaster;
import java.io.IOException;
import javax.imageio.ImageReadParam;
import javax.imageio.ImageReader;
import javax.imageio.ImageTypeSpecifier;
import org.facefit.image.Rgba;

/**
 * Between decoded AWT images and the core's RGBA images, one pixel row at a time so that no second
 * full-size copy is ever made: a decoded image is converted whole or reduced on the fly by box
 * averages (each output pixel the mean of a factor × factor block, the blocks of the last row and
 * column clipped to the image), and an RGBA image is handed to the encoders as a view on its own
 * bytes. The memory of a read is then the decoder's raster plus the (reduced) result.
 */
final class RasterRgba {
    /** 8-bit sRGB component colour models, with and without alpha (those of the standard byte types). */
    private static final ColorModel SRGB_ALPHA = new BufferedImage(1, 1, BufferedImage.TYPE_4BYTE_ABGR).getColorModel();
    private static final ColorModel SRGB = new BufferedImage(1, 1, BufferedImage.TYPE_3BYTE_BGR).getColorModel();

    private RasterRgba() {
    }

    /**
     * The smallest power-of-two factor that brings {@code w} × {@code h} within {@code maxSide} a side
     * (1 when it fits): the sizes {@link org.facefit.image.Downsample#toFit} halves to.
     */
    static int factorToFit(int w, int h, int maxSide) {
        if (maxSide < 1) throw new IllegalArgumentException("maxSide must be positive, got " + maxSide);
        int f = 1;
        while (ceilDiv(w, f) > maxSide || ceilDiv(h, f) > maxSide) f *= 2;
        return f;
    }

    static int ceilDiv(int a, int f) {
        return (int) (((long) a + f - 1) / f);
    }

    /**
     * {@code img} as RGBA reduced by {@code factor}: component images (grey, grey + alpha, RGB, RGBA,
     * 8 or 16 bits) by their stored samples (16-bit ones by the high byte, no colour management), all
     * others (palettes, packed pixels) through {@link BufferedImage#getRGB}.
     */
    static InterleavedU8 convert(BufferedImage img, int factor) {
        int w = img.getWidth(), h = img.getHeight();
        int ow = ceilDiv(w, factor), oh = ceilDiv(h, factor);
        InterleavedU8 out = new InterleavedU8(ow, oh, Rgba.BANDS);
        RowSource src = rowSource(img);
        byte[] row = new byte[w * Rgba.BANDS];
        byte[] d = out.data;
        if (factor == 1) {
            for (int y = 0; y < h; y++) {
                src.read(y, row);
                System.arraycopy(row, 0, d, out.getIndex(0, y), row.length);
            }
            return out;
        }
        int[] sum = new int[ow * Rgba.BANDS];
        for (int oy = 0; oy < oh; oy++) {
            java.util.Arrays.fill(sum, 0);
            int y0 = oy * factor, y1 = Math.min(h, y0 + factor);
            for (int y = y0; y < y1; y++) {
                src.read(y, row);
                for (int x = 0; x < w; x++) {
                    int s = x * Rgba.BANDS, t = (x / factor) * Rgba.BANDS;
                    for (int k = 0; k < Rgba.BANDS; k++) sum[t + k] += row[s + k] & 0xFF;
                }
            }
            int k0 = out.getIndex(0, oy);
            for (int ox = 0; ox < ow; ox++) {
                int n = (Math.min(w, (ox + 1) * factor) - ox * factor) * (y1 - y0);
                for (int k = 0; k < Rgba.BANDS; k++) d[k0 + ox * Rgba.BANDS + k] = (byte) ((sum[ox * Rgba.BANDS + k] + n / 2) / n);
            }
        }
        return out;
    }

    /** Reads pixel row y of an image as RGBA bytes. */
    private interface RowSource {
        void read(int y, byte[] rgba);
    }

    private static RowSource rowSource(BufferedImage img) {
        int w = img.getWidth();
        ColorModel cm = img.getColorModel();
        Raster r = img.getRaster();
        int bands = r.getNumBands();
        if (cm instanceof ComponentColorModel && bands >= 1 && bands <= 4 && cm.getNumColorComponents() == (bands >= 3 ? 3 : 1)) {
            int shift = Math.max(0, r.getSampleModel().getSampleSize(0) - 8);
            boolean grey = bands <= 2, alpha = bands == 2 || bands == 4;
            int[] samples = new int[w * bands];
            return (y, d) -> {
                r.getPixels(0, y, w, 1, samples);
                for (int x = 0, s = 0, k = 0; x < w; x++, s += bands, k += Rgba.BANDS) {
                    int rr = samples[s] >>> shift;
                    d[k] = (byte) rr;
                    d[k + 1] = (byte) (grey ? rr : samples[s + 1] >>> shift);
                    d[k + 2] = (byte) (grey ? rr : samples[s + 2] >>> shift);
                    d[k + 3] = (byte) (alpha ? samples[s + bands - 1] >>> shift : 0xFF);
                }
            };
        }
        int[] argb = new int[w];
        return (y, d) -> {
            img.getRGB(0, y, w, 1, argb, 0, w);
            for (int x = 0, k = 0; x < w; x++, k += Rgba.BANDS) {
                int p = argb[x];
                d[k] = (byte) (p >>> 16);
                d[k + 1] = (byte) (p >>> 8);
                d[k + 2] = (byte) p;
                d[k + 3] = (byte) (p >>> 24);
            }
        };
    }

    /**
     * Where a decoder writes an image straight into a new RGBA image: the image (alpha preset to opaque
     * when the file has none) and the read parameters aiming the decoder's bands at it.
     */
    record Target(InterleavedU8 rgba, ImageReadParam param, boolean grey) {
        /** The image after the decode: a grey file's samples copied into green and blue. */
        InterleavedU8 finish() {
            if (grey) {
                byte[] d = rgba.data;
                for (int y = 0; y < rgba.height; y++) {
                    for (int x = 0, k = rgba.getIndex(0, y); x < rgba.width; x++, k += Rgba.BANDS) d[k + 1] = d[k + 2] = d[k];
                }
            }
            return rgba;
        }
    }

    /**
     * A direct target for 8-bit grey, RGB or RGBA component PNGs (the decoder then needs no
     * raster of its own), or null for every other kind (palettes, 16 bits, JPEG: its decoder does not
     * write through band selections).
     */
    static Target target(ImageReader reader, String format, int w, int h) throws IOException {
        if (!format.equals("PNG")) return null;
        ImageTypeSpecifier t = reader.getRawImageType(0);
        if (t == null || !(t.getColorModel() instanceof ComponentColorModel cm)) return null;
        int bands = t.getSampleModel().getNumBands();
        for (int b = 0; b < bands; b++) if (t.getSampleModel().getSampleSize(b) != 8) return null;
        int colours = cm.getNumColorComponents();
        boolean grey = bands == 1 && colours == 1;
        boolean rgb = colours == 3 && (bands == 3 && !cm.hasAlpha() || bands == 4 && cm.hasAlpha());
        if (!grey && !rgb) return null;
        InterleavedU8 out = new InterleavedU8(w, h, Rgba.BANDS);
        ImageReadParam p = reader.getDefaultReadParam();
        if (bands < Rgba.BANDS) {
            byte[] d = out.data;
            for (int i = 3; i < d.length; i += Rgba.BANDS) d[i] = (byte) 0xFF;
            int[] used = bands == 1 ? new int[] {0} : new int[] {0, 1, 2};
            p.setSourceBands(used);
            p.setDestinationBands(used);
        }
        p.setDestination(view(out, true));
        return new Target(out, p, grey);
    }

    /** An opaque TYPE_3BYTE_BGR copy of {@code img}, made row by row (for the JPEG and BMP encoders). */
    static BufferedImage opaqueCopy(InterleavedU8 img) {
        BufferedImage b = new BufferedImage(img.width, img.height, BufferedImage.TYPE_3BYTE_BGR);
        WritableRaster r = b.getRaster();
        int[] row = new int[img.width * 3];
        byte[] d = img.data;
        for (int y = 0; y < img.height; y++) {
            for (int x = 0, k = img.getIndex(0, y), s = 0; x < img.width; x++, k += Rgba.BANDS, s += 3) {
                row[s] = d[k] & 0xFF;
                row[s + 1] = d[k + 1] & 0xFF;
                row[s + 2] = d[k + 2] & 0xFF;
            }
            r.setPixels(0, y, img.width, 1, row);
        }
        return b;
    }

    /**
     * A BufferedImage over {@code img}'s own bytes (no copy): sRGB, with alpha or with the alpha band
     * left out (an opaque view). Changing either changes the other.
     */
    static BufferedImage view(InterleavedU8 img, boolean alpha) {
        if (img.numBands != Rgba.BANDS) throw new IllegalArgumentException("image has " + img.numBands + " bands, not RGBA");
        DataBufferByte buf = new DataBufferByte(img.data, img.data.length - img.startIndex, img.startIndex);
        int[] offsets = alpha ? new int[] {0, 1, 2, 3} : new int[] {0, 1, 2};
        PixelInterleavedSampleModel sm = new PixelInterleavedSampleModel(DataBuffer.TYPE_BYTE, img.width, img.height, Rgba.BANDS,
                img.stride, offsets);
        WritableRaster raster = Raster.createWritableRaster(sm, buf, null);
        return new BufferedImage(alpha ? SRGB_ALPHA : SRGB, raster, false, null);
    }
}
