package org.facefit.facespace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.junit.jupiter.api.Test;

class VariancePlotTest {
    @Test
    void oneBarPerModeAsHighAsItsShare() {
        FaceSpace fs = FaceSpaceIOTest.small();
        InterleavedU8 img = VariancePlot.draw(fs);
        assertEquals(VariancePlot.COLUMNS * VariancePlot.PANEL_W, img.width);
        assertEquals(3 * VariancePlot.PANEL_H, img.height);
        PcaSpace g = fs.global();
        int k = g.modeCount();
        int px = 52, py = 30, pw = VariancePlot.PANEL_W - 52 - 14, ph = VariancePlot.PANEL_H - 30 - 30;
        double slot = (double) pw / k;
        int bars = 0;
        for (int i = 0; i < k; i++) {
            int cx = px + (int) Math.round((i + 0.5) * slot);
            int bh = (int) Math.round(ph * g.variance(i) / g.totalVariance());
            int height = 0;
            for (int y = py + ph - 1; y >= py; y--) {
                if ((Rgba.get(img, cx - 1, y) & 0xFFFFFF) == VariancePlot.BAR) height++;
            }
            // the cumulative line may cross a bar; a bar is never taller than its share
            assertTrue(height <= bh && height >= bh - 3, "mode " + i + ": bar " + height + " px, share " + bh + " px");
            bars++;
        }
        assertEquals(k, bars);
        assertTrue(k > 1);
    }
}
