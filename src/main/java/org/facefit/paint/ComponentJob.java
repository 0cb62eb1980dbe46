package org.facefit.paint;

import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;

/** One component's analogy on the bounding boxes of its masks, mapped back to the whole images. */
final class ComponentJob {
    private ComponentJob() {
    }

    static ComponentPainting paint(FaceComponent c, InterleavedU8 a, InterleavedU8 ap, InterleavedU8 b, GrayU8 src,
                                   GrayU8 tgt, AnalogyParams params, AnalogyMonitor monitor) {
        return paint(c, a, ap, b, src, tgt, null, params, monitor);
    }

    /** As above with a position guide over the whole images (null for none), cropped with them. */
    static ComponentPainting paint(FaceComponent c, InterleavedU8 a, InterleavedU8 ap, InterleavedU8 b, GrayU8 src,
                                   GrayU8 tgt, AnalogyGuide guide, AnalogyParams params, AnalogyMonitor monitor) {
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        long cpu0 = mx.isCurrentThreadCpuTimeSupported() ? mx.getCurrentThreadCpuTime() : 0;
        long t0 = System.nanoTime();
        int pad = 3 << params.levels();
        MaskOps.Box sb = MaskOps.bounds(src, pad), tb = MaskOps.bounds(tgt, pad);
        AnalogyResult r;
        try {
            r = ImageAnalogy.synthesize(Crops.image(a, sb), Crops.image(ap, sb), Crops.image(b, tb),
                    MaskOps.crop(src, sb), MaskOps.crop(tgt, tb), guide == null ? null : guide.foldedInto(src).crop(sb, tb),
                    params, monitor);
        } catch (AnalogyInputException e) {
            throw new PaintInputException(c.fileName() + ": " + e.getMessage());
        }
        AnalogyResult full = Crops.uncrop(r, sb, a.width, tb, b.width, b.height);
        long cpu = mx.isCurrentThreadCpuTimeSupported() ? mx.getCurrentThreadCpuTime() - cpu0 : 0;
        return new ComponentPainting(c, full, MaskOps.count(src), MaskOps.count(tgt), (System.nanoTime() - t0) / 1_000_000,
                cpu / 1_000_000);
    }
}
