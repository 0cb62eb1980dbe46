package org.facefit.ui.compare;

import java.util.Arrays;

import org.facefit.render.ColorMap;

/**
 * Per-mesh-triangle scalars for {@code SceneRenderer.setTriangleScalars} and the range its legend
 * shows. Triangles outside the measured set, and non-finite values (degenerate UV triangles), are NaN
 * and keep the surface colour. With {@link Scale#LOG} the renderer gets log10 of the values (so a few
 * huge outliers do not wash out the rest) while {@link #min()}/{@link #max()} stay in data units.
 *
 * @param scalars    #F values handed to the renderer (log10 of the data with {@link Scale#LOG})
 * @param min        smallest finite data value (data units)
 * @param max        largest finite data value (data units)
 * @param scale      how data map to colours
 * @param nanCount   triangles without a value
 * @param clipped    whether [min, max] is a percentile range (values outside take the end colours)
 */
public record HeatMap(float[] scalars, double min, double max, Scale scale, int nanCount, boolean clipped) {
    /** The colour map of the overlay and legend. */
    public static final ColorMap COLORS = ColorMap.HEAT;

    /** Linear or logarithmic colour scale. */
    public enum Scale { LINEAR, LOG }

    /** The whole finite range, or the 5th–95th percentile so a few outliers do not wash out the rest. */
    public enum Range {
        FULL, ROBUST;
        /** Percentile cut at each end for {@link #ROBUST}. */
        public static final double ROBUST_PERCENT = 5;
    }

    /** The whole range of the finite values. */
    public static HeatMap of(double[] values, int[] triangleIds, int meshTriangles, Scale scale) {
        return of(values, triangleIds, meshTriangles, scale, Range.FULL);
    }

    /**
     * @param values          one value per measured triangle
     * @param triangleIds     the mesh triangle of each value (null: values are per mesh triangle)
     * @param meshTriangles   #F of the mesh
     */
    public static HeatMap of(double[] values, int[] triangleIds, int meshTriangles, Scale scale, Range range) {
        float[] s = new float[meshTriangles];
        Arrays.fill(s, Float.NaN);
        double min = Double.POSITIVE_INFINITY, max = Double.NEGATIVE_INFINITY;
        int finite = 0;
        for (int k = 0; k < values.length; k++) {
            double x = values[k];
            if (!Double.isFinite(x) || (scale == Scale.LOG && x <= 0)) continue;
            int t = triangleIds == null ? k : triangleIds[k];
            s[t] = (float) (scale == Scale.LOG ? Math.log10(x) : x);
            min = Math.min(min, x);
            max = Math.max(max, x);
            finite++;
        }
        if (finite == 0) { min = 0; max = 1; }
        boolean clip = range == Range.ROBUST && finite > 2;
        if (clip) {
            double[] sorted = new double[finite];
            int n = 0;
            for (double x : values) if (Double.isFinite(x) && !(scale == Scale.LOG && x <= 0)) sorted[n++] = x;
            Arrays.sort(sorted);
            min = percentile(sorted, Range.ROBUST_PERCENT);
            max = percentile(sorted, 100 - Range.ROBUST_PERCENT);
        }
        return new HeatMap(s, min, max, scale, meshTriangles - finite, clip);
    }

    /** Nearest-rank percentile of sorted values. */
    public static double percentile(double[] sorted, double percent) {
        int k = (int) Math.ceil(percent / 100 * sorted.length) - 1;
        return sorted[Math.max(0, Math.min(sorted.length - 1, k))];
    }

    /** Lower end of the renderer's range (in renderer units: log10 with {@link Scale#LOG}). */
    public float rendererMin() { return (float) toScale(min); }

    /** Upper end of the renderer's range, strictly above {@link #rendererMin()}. */
    public float rendererMax() {
        float lo = rendererMin(), hi = (float) toScale(max);
        return hi > lo ? hi : Math.nextUp(lo) + Math.ulp(lo) * 8 + 1e-6f;
    }

    double toScale(double x) { return scale == Scale.LOG ? Math.log10(x) : x; }

    /** Data value at fraction t in [0, 1] of the legend (inverse of the colour scale). */
    public double valueAt(double t) {
        double lo = toScale(min), hi = toScale(max);
        double s = lo + t * (hi - lo);
        return scale == Scale.LOG ? Math.pow(10, s) : s;
    }

    /** Colour (0xRRGGBB) of a data value, as the renderer draws it. */
    public int colorOf(double x) {
        double lo = rendererMin(), hi = rendererMax();
        return COLORS.rgb(Math.max(0, Math.min(1, (toScale(x) - lo) / (hi - lo))));
    }
}
