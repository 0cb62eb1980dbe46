package org.facefit.ui.compare;

import static org.junit.jupiter.api.Assertions.*;

import org.facefit.quality.MappingQuality;
import org.facefit.teach.TeachData;
import org.facefit.teach.TeachPipeline;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

class HeatMapTest {
    /** float storage of the renderer's scalars. */
    static final double TOL_FLOAT = 1e-6;

    @Test
    void rangeIsTheFiniteDataAndTrianglesLandInPlace() {
        double[] v = {2.0, Double.POSITIVE_INFINITY, 0.5, 8.0, Double.NaN};
        int[] ids = {4, 0, 2, 7, 1};
        HeatMap lin = HeatMap.of(v, ids, 9, HeatMap.Scale.LINEAR);
        assertEquals(0.5, lin.min());
        assertEquals(8.0, lin.max());
        assertEquals(9, lin.scalars().length);
        assertEquals(2.0, lin.scalars()[4], TOL_FLOAT);
        assertEquals(8.0, lin.scalars()[7], TOL_FLOAT);
        assertTrue(Float.isNaN(lin.scalars()[0]), "∞ (degenerate) keeps the surface colour");
        assertTrue(Float.isNaN(lin.scalars()[3]), "an unmeasured triangle keeps the surface colour");
        assertEquals(9 - 3, lin.nanCount(), "9 triangles, 3 finite values");
        assertEquals(lin.min(), lin.valueAt(0), TOL_FLOAT);
        assertEquals(lin.max(), lin.valueAt(1), TOL_FLOAT);

        HeatMap log = HeatMap.of(v, ids, 9, HeatMap.Scale.LOG);
        assertEquals(0.5, log.min());
        assertEquals(8.0, log.max());
        assertEquals(Math.log10(8.0), log.scalars()[7], TOL_FLOAT);
        assertEquals(2.0, log.valueAt(0.5), 1e-9, "the middle of a log legend is the geometric mean");
        assertEquals(HeatMap.COLORS.rgb(0), log.colorOf(0.5));
        assertEquals(HeatMap.COLORS.rgb(1), log.colorOf(8.0));
    }

    @Test
    void legendShowsTheDataRangeOfTheMapping() throws Exception {
        TeachData d = org.facefit.ui.teach.TeachFixture.defaultProject();
        for (DistortionMetric m : DistortionMetric.values()) {
            double[] values = m.values(d.quality());
            double min = Double.POSITIVE_INFINITY, max = Double.NEGATIVE_INFINITY;
            for (double x : values) if (Double.isFinite(x)) { min = Math.min(min, x); max = Math.max(max, x); }
            HeatMap h = HeatMap.of(values, d.regionTriangles(), d.triangles().length / 3, HeatMap.Scale.LINEAR);
            ColorLegend legend = new ColorLegend();
            legend.show(h, m.label());
            assertEquals(min, h.min());
            assertEquals(max, h.max());
            assertEquals(ColorLegend.format(min), legend.minLabel());
            assertEquals(ColorLegend.format(max), legend.maxLabel());
            assertTrue(h.rendererMax() > h.rendererMin());

            // robust range: the 5th and 95th nearest-rank percentiles of the finite values
            double[] finite = java.util.Arrays.stream(values).filter(Double::isFinite).sorted().toArray();
            HeatMap r = HeatMap.of(values, d.regionTriangles(), d.triangles().length / 3, HeatMap.Scale.LINEAR, HeatMap.Range.ROBUST);
            assertEquals(finite[(int) Math.ceil(0.05 * finite.length) - 1], r.min());
            assertEquals(finite[(int) Math.ceil(0.95 * finite.length) - 1], r.max());
            legend.show(r, m.label());
            assertEquals("≥ " + ColorLegend.format(r.max()), legend.maxLabel());
        }
    }

    @Test
    void metricsTableNamesEveryNumber() {
        MappingQuality q = new MappingQuality(1.5, 3.25, 2, 1, 1.1, 2.2, 1.3, 4.4, new double[0], new double[0], new double[0], new boolean[0]);
        String html = MetricsPanel.html(q, null);
        for (String s : new String[] {"1.5000", "3.2500", "<td align=right>2</td>", "<td align=right>1</td>", "1.1000", "2.2000", "1.3000", "4.4000", "–"}) {
            assertTrue(html.contains(s), s + " missing in " + html);
        }
    }
}
