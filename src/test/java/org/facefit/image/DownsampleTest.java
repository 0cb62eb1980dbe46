package org.facefit.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import boofcv.struct.image.InterleavedU8;
import org.junit.jupiter.api.Test;

/** Halving by 2 × 2 box means until an image fits a side. */
class DownsampleTest {
    @Test
    void anImageThatFitsIsReturnedItself() {
        InterleavedU8 img = new InterleavedU8(64, 32, 4);
        assertSame(img, Downsample.toFit(img, 64));
    }

    @Test
    void halvesUntilItFitsAndAveragesBlocks() {
        // 10 x 5, odd height: a vertical gradient in red, a checkerboard in green
        InterleavedU8 img = new InterleavedU8(10, 5, 4);
        for (int y = 0; y < 5; y++) {
            for (int x = 0; x < 10; x++) {
                img.setBand(x, y, 0, (byte) (40 * y));
                img.setBand(x, y, 1, (byte) (((x + y) & 1) == 0 ? 200 : 0));
                img.setBand(x, y, 3, (byte) 255);
            }
        }
        InterleavedU8 half = Downsample.toFit(img, 5);
        assertEquals(5, half.width);
        assertEquals(3, half.height);
        assertEquals((0 + 0 + 40 + 40 + 2) / 4, half.getBand(1, 0, 0) & 0xFF);
        assertEquals(160, half.getBand(1, 2, 0) & 0xFF, "the odd last row counted twice");
        assertEquals(100, half.getBand(3, 1, 1) & 0xFF, "a checkerboard block is its mean");
        assertEquals(255, half.getBand(4, 2, 3) & 0xFF);
        InterleavedU8 quarter = Downsample.toFit(img, 2);
        assertEquals(2, quarter.width);
        assertEquals(1, quarter.height);
    }
}
