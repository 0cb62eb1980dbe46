package org.facefit.paint;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.file.Files;
import java.util.List;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Test;

/** Each component copies only from its own example region; the joined texture has no seam at the overlap. */
class ComponentPainterTest {
    static final int W = 64;
    static final int MARGIN = 3;
    /** Seam bound as in {@link LaplacianBlendTest}, for the column where the components meet. */
    static final double MAX_SEAM_GRADIENT_RATIO = 1.5;

    @Test
    void componentsUseOnlyTheirRegionAndJoinSmoothly() throws IOException {
        InterleavedU8 a = TestImages.half(W, W, 4, false);
        InterleavedU8 b = TestImages.half(W, W, 4, true);
        InterleavedU8 ap = TestImages.colourShift(a);
        for (int y = W / 2; y < W; y++) {
            for (int x = 0; x < W; x++) {
                ap.setBand(x, y, 1, (byte) Math.min(255, ap.getBand(x, y, 1) + 50));
            }
        }
        GrayU8 srcTop = rect(0, W / 2);
        GrayU8 srcBottom = rect(W / 2, W);
        GrayU8 tgtLeft = cols(0, W / 2 + MARGIN);
        GrayU8 tgtRight = cols(W / 2 - MARGIN, W);
        List<ComponentPainter.Component> cs = List.of(new ComponentPainter.Component("left", srcTop, tgtLeft),
                new ComponentPainter.Component("right", srcBottom, tgtRight));
        ComponentPainter.Painting p = ComponentPainter.paint(a, ap, b, cs, AnalogyParams.defaults(), AnalogyMonitor.NONE);
        Files.createDirectories(ImageAnalogyTest.OUT);
        ImageFiles.writePng(ImageAnalogyTest.side(a, ap, b, p.image()), ImageAnalogyTest.OUT.resolve("components.png"));
        for (int k = 0; k < 2; k++) {
            GrayU8 src = cs.get(k).sourceMask();
            int[] s = p.components().get(k).source();
            for (int i = 0; i < s.length; i++) {
                boolean inTarget = cs.get(k).targetMask().data[i] != 0;
                assertEquals(inTarget, s[i] >= 0, cs.get(k).name() + " pixel " + i);
                if (s[i] >= 0) assertTrue(src.data[s[i]] != 0, cs.get(k).name() + " copied outside its region");
            }
        }
        double ratio = LaplacianBlendTest.seamRatio(ColourPlanes.rgb(p.image()), W);
        InterleavedU8 hard = new InterleavedU8(W, W, 4);
        for (int y = 0; y < W; y++) {
            for (int x = 0; x < W; x++) {
                InterleavedU8 from = p.components().get(x < W / 2 ? 0 : 1).image();
                for (int c = 0; c < 4; c++) hard.setBand(x, y, c, (byte) from.getBand(x, y, c));
            }
        }
        double hardRatio = LaplacianBlendTest.seamRatio(ColourPlanes.rgb(hard), W);
        System.out.printf("component seam gradient ratio %.2f (hard cut %.2f)%n", ratio, hardRatio);
        assertTrue(hardRatio > ratio, "blending must lower the seam: " + ratio + " vs hard cut " + hardRatio);
        assertTrue(ratio <= MAX_SEAM_GRADIENT_RATIO, "seam gradient ratio " + ratio);
    }

    private static GrayU8 rect(int y0, int y1) {
        GrayU8 m = new GrayU8(W, W);
        for (int y = y0; y < y1; y++) for (int x = 0; x < W; x++) m.set(x, y, 1);
        return m;
    }

    private static GrayU8 cols(int x0, int x1) {
        GrayU8 m = new GrayU8(W, W);
        for (int y = 0; y < W; y++) for (int x = x0; x < x1; x++) m.set(x, y, 1);
        return m;
    }
}
