package org.facefit.quality;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class MappingQualityMeterTest {
    static final double TOL = 1e-12;
    /** Two triangles of the unit square in 3D (tilted out of the xy plane to test the 3D side). */
    static final double[] SQUARE = {0, 0, 0, 1, 0, 0, 1, 1, 1, 0, 1, 1};
    static final int[] TRIS = {0, 1, 2, 0, 2, 3};
    static final double S = Math.sqrt(2);

    @Test
    void isometryScoresOne() {
        double[] uv = {0, 0, 0.5, 0, 0.5, 0.5 * S, 0, 0.5 * S}; // scaled isometry
        MappingQuality q = MappingQualityMeter.measure(SQUARE, TRIS, uv, new int[0], new double[0], 512, 512);
        assertEquals(1, q.stretchL2(), TOL);
        assertEquals(1, q.stretchLInf(), TOL);
        assertEquals(1, q.angleDistortionMax(), TOL);
        assertEquals(0, q.flippedTriangles());
        assertEquals(0, q.degenerateTriangles());
    }

    @Test
    void anisotropicScaleGivesKnownStretchAndAngleDistortion() {
        // u stretched twice as much as v: σ1/σ2 = 2; L2 = sqrt((1/4 + 1)/2) · sqrt(2), L∞ = sqrt(2)
        double[] uv = {0, 0, 2, 0, 2, S, 0, S};
        MappingQuality q = MappingQualityMeter.measure(SQUARE, TRIS, uv, new int[0], new double[0], 512, 512);
        assertEquals(2, q.angleDistortionMean(), TOL);
        assertEquals(Math.sqrt(0.625) * S, q.stretchL2(), TOL);
        assertEquals(S, q.stretchLInf(), TOL);
    }

    @Test
    void countsFlipsDegeneraciesAndFeatureErrorInPixels() {
        double[] p = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0, 2, 1, 0};
        int[] t = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
        double[] uv = {0, 0, 0.5, 0, 0.5, 0.5, 0, 0.5, 0.25, 0.1, 0.75, 0.5}; // triangle 2 folded back
        MappingQuality q = MappingQualityMeter.measure(p, t, uv, new int[] {0, 2}, new double[] {1.0 / 512, 0, 0.5, 0.5}, 512, 512);
        assertEquals(1, q.flippedTriangles());
        assertTrue(q.triangleFlipped()[2]);
        assertEquals(0.5, q.featureErrorMeanPx(), TOL);
        assertEquals(1, q.featureErrorMaxPx(), TOL);
        double[] deg = {0, 0, 0.5, 0, 0.5, 0.5, 0, 0.5, 0.5, 0, 0.5, 0.5};
        MappingQuality d = MappingQualityMeter.measure(p, t, deg, new int[0], new double[0], 512, 512);
        assertEquals(2, d.degenerateTriangles());
        assertTrue(Double.isInfinite(d.triangleStretchL2()[2]));
    }
}
