package org.facefit.facespace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.anthropometry.SourceSet;
import org.junit.jupiter.api.Test;

/**
 * The norm-fitted mean weights: the bundled file is what the fit gives today, and a population drawn
 * round them meets the norms more often than one drawn round zero.
 */
class NormFitTest {
    /** The bundled means are rounded to 1e-3. */
    static final double ROUNDING = 5e-4 + 1e-9;
    /**
     * Share of a 40-face population's measurements within ±2 SD of the men's norms, fitted means
     * against zero means (same seed, same σ): measured 0.871 against 0.619.
     */
    static final double MIN_GAIN = 0.15;

    @Test
    void bundledMeansAreTheFitsResult() throws IOException {
        ReferenceModel ref = ReferenceModel.embedded();
        AnthropometryTable t = AnthropometryTable.embedded();
        Map<String, Double> fit = NormFit.fit(TargetLibrary.embedded(), ref.mesh().positions(), ref,
                t.constraintSet(SourceSet.WEINBERG_2016, "F"), t.constraintSet(SourceSet.WEINBERG_2016, "M"), 100);
        Map<String, Double> bundled = PopulationSampler.embeddedMeans();
        for (Map.Entry<String, Double> e : fit.entrySet()) {
            assertEquals(e.getValue(), bundled.getOrDefault(e.getKey(), 0.0), ROUNDING, e.getKey());
            assertTrue(Math.abs(e.getValue()) <= NormFit.MAX_WEIGHT, e.getKey() + " within the bound");
        }
    }

    @Test
    void fittedMeansBringThePopulationWithinTheNorms() throws IOException {
        ReferenceModel ref = ReferenceModel.embedded();
        TargetLibrary lib = TargetLibrary.embedded();
        ConstraintSet men = AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "M");
        PopulationSampler.Config c = PopulationSampler.Config.defaults().withCount(40).withSeed(5);
        double fitted = within(new PopulationSampler(lib, ref.mesh().positions()).sampleAligned(c, ref), ref, men);
        double zero = within(new PopulationSampler(lib, ref.mesh().positions(), Map.of()).sampleAligned(c, ref), ref, men);
        System.out.printf(Locale.ROOT, "within ±2 SD of the men's norms: fitted %.3f, zero means %.3f%n", fitted, zero);
        assertTrue(fitted > zero + MIN_GAIN, "within ±2 SD: fitted " + fitted + ", zero means " + zero);
    }

    private static double within(List<double[]> faces, ReferenceModel ref, ConstraintSet set) {
        FaceMeasurer m = new FaceMeasurer(set, 100);
        int in = 0, all = 0;
        for (double[] f : faces) {
            AnthropometryReport r = m.measure(f, ref.landmarks());
            for (AnthropometryReport.MeasuredValue v : r.measurements()) {
                all++;
                if (Math.abs(v.z()) <= 2) in++;
            }
        }
        return in / (double) all;
    }
}
