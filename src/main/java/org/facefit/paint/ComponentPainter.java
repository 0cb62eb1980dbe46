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
        for (int k = 0; k < components.size(); k++) {
            Component c = components.get(k);
            AnalogyMonitor part = share(monitor, k, components.size());
            try {
                results.add(ImageAnalogy.synthesize(a, aFiltered, b, c.sourceMask(), c.targetMask(), params, part));
            } catch (AnalogyInputException e) {
                throw new AnalogyInputException("component " + c.name() + ": " + e.getMessage());
            }
        }
        List<GrayU8> weights = new ArrayList<>();
        for (AnalogyResult r : results) weights.add(r.target());
        return new Painting(blend(results, weights, BLEND_LEVELS), results);
    }

    /**
     * Multi-band blend of synthesised layers: layer k weighted by {@code weights.get(k)} (0/1 masks; a pixel where
     * every weight is 0 but some layer was synthesised takes the layers' blend there too, through the coarser levels
     * of the weights' pyramids). Pixels in no layer's target are transparent black.
     */
    static InterleavedU8 blend(List<AnalogyResult> results, List<GrayU8> weights, int levels) {
        int w = results.get(0).image().width, h = results.get(0).image().height;
        List<Planar<GrayF32>> layers = new ArrayList<>();
        List<GrayF32> ws = new ArrayList<>();
        GrayU8 covered = new GrayU8(w, h);
        for (int k = 0; k < results.size(); k++) {
            AnalogyResult r = results.get(k);
            Planar<GrayF32> layer = ColourPlanes.rgb(r.image());
            GrayF32 wk = new GrayF32(w, h);
            GrayU8 m = weights.get(k);
            for (int i = 0; i < wk.data.length; i++) {
                if (m.data[i] != 0) wk.data[i] = 1;
                if (r.target().data[i] != 0) covered.data[i] = 1;
            }
            fillOutside(layer, r.target());
            layers.add(layer);
            ws.add(wk);
        }
        Planar<GrayF32> blended = LaplacianBlend.blend(layers, ws, levels);
        InterleavedU8 out = ColourPlanes.toRgba(blended);
        for (int i = 0; i < covered.data.length; i++) {
            if (covered.data[i] != 0) continue;
            int o = out.startIndex + (i / out.width) * out.stride + (i % out.width) * 4;
            for (int c = 0; c < 4; c++) out.data[o + c] = 0;
        }
        return out;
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
