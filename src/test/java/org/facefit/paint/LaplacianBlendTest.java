package org.facefit.paint;

import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.InterleavedU8;
import boofcv.struct.image.Planar;
import java.io.IOException;
import java.nio.file.Files;
import java.util.List;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Test;

/** Multi-band blending reconstructs a single layer exactly and joins differently tinted layers without a seam. */
class LaplacianBlendTest {
    /** A lone layer with weight 1 comes back within this (0–255 scale). */
    static final double RECONSTRUCTION_TOLERANCE = 1e-2;
    /** Mean |∂x| over the 4 columns around the seam may be at most this multiple of the mean |∂x| elsewhere. */
    static final double MAX_SEAM_GRADIENT_RATIO = 1.25;
    static final int W = 96;

    @Test
    void singleLayerReconstructs() {
        Planar<GrayF32> img = ColourPlanes.rgb(TestImages.texture(W, 70, 3));
        GrayF32 one = new GrayF32(W, 70);
        one.data = new float[W * 70];
        java.util.Arrays.fill(one.data, 1f);
        Planar<GrayF32> out = LaplacianBlend.blend(List.of(img), List.of(one), 5);
        double max = 0;
        for (int c = 0; c < 3; c++) {
            for (int i = 0; i < one.data.length; i++) {
                max = Math.max(max, Math.abs(out.getBand(c).data[i] - img.getBand(c).data[i]));
            }
        }
        assertTrue(max <= RECONSTRUCTION_TOLERANCE, "reconstruction error " + max);
    }

    @Test
    void tintedHalvesJoinWithoutSeam() throws IOException {
        InterleavedU8 base = TestImages.texture(W, W, 9);
        Planar<GrayF32> red = ColourPlanes.rgb(base);
        Planar<GrayF32> blue = ColourPlanes.rgb(base);
        for (int i = 0; i < W * W; i++) {
            red.getBand(0).data[i] += 60;
            blue.getBand(2).data[i] += 60;
            blue.getBand(0).data[i] -= 30;
        }
        GrayF32 left = new GrayF32(W, W);
        GrayF32 right = new GrayF32(W, W);
        for (int y = 0; y < W; y++) {
            for (int x = 0; x < W; x++) (x < W / 2 ? left : right).set(x, y, 1);
        }
        Planar<GrayF32> blended = LaplacianBlend.blend(List.of(red, blue), List.of(left, right), 6);
        Planar<GrayF32> hard = LaplacianBlend.blend(List.of(red, blue), List.of(left, right), 1);
        Files.createDirectories(ImageAnalogyTest.OUT);
        ImageFiles.writePng(ImageAnalogyTest.side(ColourPlanes.toRgba(hard), ColourPlanes.toRgba(blended)),
                ImageAnalogyTest.OUT.resolve("blend.png"));
        double blendedRatio = seamRatio(blended, W);
        double hardRatio = seamRatio(hard, W);
        System.out.printf("seam gradient ratio: blended %.2f, hard cut %.2f%n", blendedRatio, hardRatio);
        assertTrue(hardRatio > MAX_SEAM_GRADIENT_RATIO, "the hard cut must show a seam: " + hardRatio);
        assertTrue(blendedRatio <= MAX_SEAM_GRADIENT_RATIO, "blended seam gradient ratio " + blendedRatio);
    }

    /** Mean |∂x| (summed over RGB) in the columns width/2−2 … width/2+1 divided by the mean over all other columns. */
    static double seamRatio(Planar<GrayF32> img, int width) {
        double seam = 0;
        double rest = 0;
        long ns = 0;
        long nr = 0;
        for (int y = 0; y < img.height; y++) {
            for (int x = 0; x < img.width - 1; x++) {
                double g = 0;
                for (int c = 0; c < 3; c++) g += Math.abs(img.getBand(c).get(x + 1, y) - img.getBand(c).get(x, y));
                if (x >= width / 2 - 2 && x < width / 2 + 2) {
                    seam += g;
                    ns++;
                } else {
                    rest += g;
                    nr++;
                }
            }
        }
        return (seam / ns) / (rest / nr);
    }
}
