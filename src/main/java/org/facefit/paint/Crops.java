package org.facefit.paint;

import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.util.Arrays;

/** Cropping an analogy's images to boxes and putting its result back into the whole images. */
final class Crops {
    private Crops() {
    }

    /** A copy of a box of an interleaved image. */
    static InterleavedU8 image(InterleavedU8 img, MaskOps.Box b) {
        InterleavedU8 out = new InterleavedU8(b.width(), b.height(), img.numBands);
        int row = b.width() * img.numBands;
        for (int y = 0; y < b.height(); y++) {
            System.arraycopy(img.data, img.getIndex(b.x0(), b.y0() + y), out.data, out.getIndex(0, y), row);
        }
        return out;
    }

    /**
     * The cropped result as one over the whole target (transparent black outside the box), its sources as indices
     * into the whole example of width {@code exampleWidth}.
     */
    static AnalogyResult uncrop(AnalogyResult r, MaskOps.Box sb, int exampleWidth, MaskOps.Box tb, int width, int height) {
        InterleavedU8 img = new InterleavedU8(width, height, 4);
        int[] source = new int[width * height];
        Arrays.fill(source, -1);
        GrayU8 target = new GrayU8(width, height);
        InterleavedU8 ri = r.image();
        for (int y = 0; y < tb.height(); y++) {
            System.arraycopy(ri.data, ri.getIndex(0, y), img.data, img.getIndex(tb.x0(), tb.y0() + y), 4 * tb.width());
            for (int x = 0; x < tb.width(); x++) {
                int i = y * tb.width() + x, o = (tb.y0() + y) * width + tb.x0() + x;
                target.data[o] = r.target().data[i];
                int s = r.source()[i];
                if (s >= 0) source[o] = (sb.y0() + s / sb.width()) * exampleWidth + sb.x0() + s % sb.width();
            }
        }
        return new AnalogyResult(img, source, target, r.coherentFraction());
    }
}
