package org.facefit.template;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.facefit.curve.CurveFrame;
import org.facefit.curve.ParabolicCurve3D;
import org.joml.Vector3d;
import org.junit.jupiter.api.Test;

/** The fitter gives back the parameters of points sampled from known curves. */
class TemplateFitterTest {
    /** Noise-free data: LM on exact residuals converges to rounding. */
    static final double TOL_EXACT_PARAM = 1e-7;
    static final double TOL_EXACT_FRAME = 1e-6;
    /** Noise σ = 1 mm-ish (0.002 dm) over ~100 points: parameters within a few σ/√n·(leverage). */
    static final double NOISE = 0.002;
    static final double TOL_NOISY_PARAM = 0.004;
    static final double TOL_NOISY_FRAME = 0.02;
    /** The fitted curves' RMS distance to the noisy points is about the noise (3D σ√… ≤ 2σ). */
    static final double TOL_NOISY_RMS = 2 * NOISE;

    static final Vector3d OUT = new Vector3d(0, 0, 1);
    static final CurveFrame TRUE_FRAME = CurveFrame.fromXAxis(new Vector3d(0.02, 6.61, 1.40), new Vector3d(1, 0.05, -0.08), OUT);
    static final double L = 0.25;
    static final double[][] MOUTH_WH = {{0.09, 0.15}, {0.10, 0.14}, {0.012, 0.135}, {-0.012, 0.13}, {-0.11, 0.10}};

    static MouthTemplate trueMouth() {
        MouthTemplate m = new MouthTemplate(TRUE_FRAME, L);
        m.setPeakFraction(0.2);
        List<String> names = m.curveNames();
        for (int i = 0; i < names.size(); i++) m.setCurveHeights(names.get(i), MOUTH_WH[i][0], MOUTH_WH[i][1]);
        return m;
    }

    static Map<String, double[]> sample(FeatureTemplate t, int n, double noise, long seed) {
        Random rnd = new Random(seed);
        Map<String, double[]> out = new LinkedHashMap<>();
        for (String name : t.curveNames()) {
            double[] p = t.curve(name).sampleByArcLength(n);
            for (int i = 0; i < p.length; i++) p[i] += noise * rnd.nextGaussian();
            out.put(name, p);
        }
        return out;
    }

    static void assertParams(FeatureTemplate expected, FeatureTemplate actual, double tol) {
        double[] e = expected.parameters(), a = actual.parameters();
        for (int i = 0; i < e.length; i++) assertEquals(e[i], a[i], tol, expected.parameterNames().get(i));
    }

    @Test
    void exactMouthPointsWithKnownCornersGiveTheParametersBack() {
        MouthTemplate truth = trueMouth();
        MouthTemplate fit = new MouthTemplate(CurveFrame.IDENTITY, 1);
        TemplateFitter.Result r = new TemplateFitter().fit(fit, sample(truth, 20, 0, 1),
                truth.curve(MouthTemplate.MIDDLE1).point(-L), truth.curve(MouthTemplate.MIDDLE1).point(L), OUT);
        assertParams(truth, fit, TOL_EXACT_PARAM);
        assertTrue(fit.frame().maxDifference(TRUE_FRAME) < TOL_EXACT_FRAME, fit.frame().toString());
        assertEquals(0.2, fit.peakFraction(), TOL_EXACT_PARAM);
        assertTrue(r.rmsDistance() < TOL_EXACT_PARAM);
    }

    @Test
    void softCornersRefineFromAPerturbedStart() {
        MouthTemplate truth = trueMouth();
        MouthTemplate fit = new MouthTemplate(CurveFrame.IDENTITY, 1);
        double[] a = truth.curve(MouthTemplate.MIDDLE1).point(-L), b = truth.curve(MouthTemplate.MIDDLE1).point(L);
        a[1] += 0.01; // corners off by 1 mm: with soft corners LM recovers the true frame and L
        b[2] -= 0.01;
        new TemplateFitter().cornersFixed(false).fit(fit, sample(truth, 20, 0, 6), a, b, OUT);
        assertParams(truth, fit, TOL_EXACT_PARAM);
        assertTrue(fit.frame().maxDifference(TRUE_FRAME) < TOL_EXACT_FRAME, fit.frame().toString());
    }

    @Test
    void exactMouthPointsWithoutCornersGiveTheParametersBack() {
        MouthTemplate truth = trueMouth();
        MouthTemplate fit = new MouthTemplate(CurveFrame.IDENTITY, 1);
        // the upper partial curves are dropped so the principal axis is the only start: harder
        Map<String, double[]> pts = sample(truth, 15, 0, 2);
        new TemplateFitter().fit(fit, pts, new Vector3d(1, 0, 0), OUT);
        assertParams(truth, fit, TOL_EXACT_PARAM);
        assertTrue(fit.frame().maxDifference(TRUE_FRAME) < TOL_EXACT_FRAME, fit.frame().toString());
    }

    @Test
    void noisyMouthPointsGiveTheParametersBackWithinTheNoise() {
        MouthTemplate truth = trueMouth();
        MouthTemplate fit = new MouthTemplate(CurveFrame.IDENTITY, 1);
        TemplateFitter.Result r = new TemplateFitter().fit(fit, sample(truth, 25, NOISE, 3), new Vector3d(1, 0, 0), OUT);
        assertParams(truth, fit, TOL_NOISY_PARAM);
        assertTrue(fit.frame().maxDifference(TRUE_FRAME) < TOL_NOISY_FRAME, fit.frame().toString());
        assertTrue(r.rmsDistance() < TOL_NOISY_RMS, "rms " + r.rmsDistance());
    }

    @Test
    void eyeWithNoiseAndClosedMouthExact() {
        CurveFrame eyeFrame = CurveFrame.fromXAxis(new Vector3d(-0.32, 7.28, 1.33), new Vector3d(1, -0.02, 0.17), OUT);
        EyeTemplate truth = new EyeTemplate(eyeFrame, 0.115);
        truth.setCurveHeights(EyeTemplate.UPPER, 0.05, 0.03);
        truth.setCurveHeights(EyeTemplate.LOWER, -0.028, 0.02);
        EyeTemplate fit = new EyeTemplate(CurveFrame.IDENTITY, 1);
        new TemplateFitter().fit(fit, sample(truth, 30, NOISE / 2, 4), new Vector3d(1, 0, 0), OUT);
        assertParams(truth, fit, TOL_NOISY_PARAM);

        MouthTemplate closed = trueMouth();
        closed.setState(MouthTemplate.State.CLOSED);
        assertEquals(List.of("upper1", "upper2", "middle", "lower"), closed.curveNames());
        MouthTemplate fitClosed = new MouthTemplate(CurveFrame.IDENTITY, 1);
        fitClosed.setState(MouthTemplate.State.CLOSED);
        new TemplateFitter().fit(fitClosed, sample(closed, 20, 0, 5), new Vector3d(1, 0, 0), OUT);
        assertParams(closed, fitClosed, TOL_EXACT_PARAM);
    }

    @Test
    void templateParameterVectorRoundTripsAndStatesMerge() {
        MouthTemplate m = trueMouth();
        assertEquals(11, m.parameters().length);
        assertEquals("w_middle2", m.parameterNames().get(7));
        MouthTemplate c = m.copy();
        c.setParameter("w_lower", -0.2);
        assertEquals(-0.11, m.parameter("w_lower"), 0, "copy() is independent");
        assertEquals(-0.2, c.curve("lower").w(), 0);
        m.setState(MouthTemplate.State.CLOSED);
        assertEquals(9, m.parameters().length);
        assertEquals(0.5 * (0.012 - 0.012), m.curve("middle").w(), 1e-15);
        ParabolicCurve3D u1 = m.curve("upper1");
        assertEquals(-L, u1.t0(), 0);
        assertEquals(-0.2 * L, u1.t1(), 1e-15);
        assertThrows(IllegalArgumentException.class, () -> m.curve("middle1"));
        assertThrows(IllegalArgumentException.class, () -> m.setParameters(new double[3]));
        assertEquals(4 * 7 * 3, m.sampleContour(7).length);
    }
}
