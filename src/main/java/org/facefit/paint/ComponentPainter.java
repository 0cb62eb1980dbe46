package org.facefit.paint;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import boofcv.struct.image.Planar;
import java.util.ArrayList;
import java.util.List;

/**
 * Facial texture analogies per component (crafting paper §4, Fig. 3): one {@link ImageAnalogy} per face component,
 * each copying only from its own region of the example and synthesising only its own (margin-widened) region of
 * the target, joined by {@link LaplacianBlend multi-band blending}. Component masks are given by the caller.
 */
public final class ComponentPainter {
    /** Pyramid levels of the blend. */
    public static final int BLEND_LEVELS = 5;

    private ComponentPainter() {
    }

    /** One component: where it lies in the example (A, A′) and in the target (B). */
    public record Component(String name, GrayU8 sourceMask, GrayU8 targetMask) {
    }

    /** The painted target and each component's own analogy (same order as the components). */
    public record Painting(InterleavedU8 image, List<AnalogyResult> components) {
    }

    /**
     * Paints B′ component by component; progress runs over all components. Pixels of B in no target mask are
     * transparent black.
     */
    public static Painting paint(InterleavedU8 a, InterleavedU8 aFiltered, InterleavedU8 b, List<Component> components,
                                 AnalogyParams params, AnalogyMonitor monitor) {
        if (components.isEmpty()) throw new AnalogyInputException("no face components to paint");
        List<AnalogyResult> results = new ArrayList<>();
        List<Planar<GrayF32>> layers = new ArrayList<>();
        List<GrayF32> weights = new ArrayList<>();
        GrayU8 covered = new GrayU8(b.width, b.height);
        for (int k = 0; k < components.size(); k++) {
            Component c = components.get(k);
            AnalogyMonitor part = share(monitor, k, components.size());
            AnalogyResult r;
            try {
                r = ImageAnalogy.synthesize(a, aFiltered, b, c.sourceMask(), c.targetMask(), params, part);
            } catch (AnalogyInputException e) {
                throw new AnalogyInputException("component " + c.name() + ": " + e.getMessage());
            }
            results.add(r);
            Planar<GrayF32> layer = ColourPlanes.rgb(r.image());
            GrayF32 w = new GrayF32(b.width, b.height);
            for (int i = 0; i < w.data.length; i++) {
                if (r.target().data[i] != 0) {
                    w.data[i] = 1;
                    covered.data[i] = 1;
                }
            }
            fillOutside(layer, r.target());
            layers.add(layer);
            weights.add(w);
        }
        Planar<GrayF32> blended = LaplacianBlend.blend(layers, weights, BLEND_LEVELS);
        InterleavedU8 out = ColourPlanes.toRgba(blended);
        for (int i = 0; i < covered.data.length; i++) {
            if (covered.data[i] != 0) continue;
            int o = out.startIndex + (i / out.width) * out.stride + (i % out.width) * 4;
            for (int c = 0; c < 4; c++) out.data[o + c] = 0;
        }
        return new Painting(out, results);
    }

    /** Outside its mask a layer takes its mean colour inside, so the blend does not pull in black. */
    private static void fillOutside(Planar<GrayF32> layer, GrayU8 mask) {
        for (int c = 0; c < 3; c++) {
            float[] d = layer.getBand(c).data;
            double sum = 0;
            long n = 0;
            for (int i = 0; i < d.length; i++) {
                if (mask.data[i] != 0) {
                    sum += d[i];
                    n++;
                }
            }
            float mean = (float) (sum / Math.max(1, n));
            for (int i = 0; i < d.length; i++) if (mask.data[i] == 0) d[i] = mean;
        }
    }

    private static AnalogyMonitor share(AnalogyMonitor m, int k, int n) {
        return new AnalogyMonitor() {
            @Override
            public void progress(long done, long total) {
                m.progress(k * total + done, n * total);
            }

            @Override
            public boolean cancelled() {
                return m.cancelled();
            }
        };
    }
}
