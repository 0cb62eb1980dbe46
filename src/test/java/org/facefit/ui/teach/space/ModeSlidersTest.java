package org.facefit.ui.teach.space;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.EnumMap;
import java.util.List;

import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.PcaBuilder;
import org.facefit.facespace.PcaSpace;
import org.facefit.facespace.PopulationSampler;
import org.facefit.facespace.ReferenceModel;
import org.facefit.facespace.TargetLibrary;
import org.junit.jupiter.api.Test;

/** The mode sliders' face on a synthetic two-mode space of three vertices (no AWT). */
class ModeSlidersTest {
    /** Round-off of S̄ + Σ c √λ u over nine coordinates. */
    static final double TOL = 1e-12;
    static final double[] MEAN = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    static final double[] U1 = unit(9, 0), U2 = unit(9, 4);
    static final double[] VAR = {4, 0.25};

    static double[] unit(int n, int k) {
        double[] u = new double[n];
        u[k] = 1;
        return u;
    }

    static FaceSpace space() {
        PcaSpace g = new PcaSpace(new int[] {0, 1, 2}, MEAN, new double[][] {U1, U2}, VAR, 5, 10);
        return new FaceSpace(3, 0.98, g, new EnumMap<>(FaceRegion.class));
    }

    @Test
    void zeroCoefficientsGiveTheMeanFace() {
        ModeSliders s = new ModeSliders(space(), 6);
        assertEquals(2, s.count(), "no more sliders than modes");
        assertTrue(s.atMean());
        assertArrayEquals(MEAN, s.face(), TOL);
    }

    @Test
    void oneSdMovesTheFaceBySqrtLambdaAlongTheMode() {
        ModeSliders s = new ModeSliders(space(), 2);
        s.set(0, 1);
        s.set(1, -2);
        double[] f = s.face();
        double[] expected = MEAN.clone();
        expected[0] += 1 * Math.sqrt(VAR[0]);
        expected[4] += -2 * Math.sqrt(VAR[1]);
        assertArrayEquals(expected, f, TOL);
        assertFalse(s.atMean());
        s.reset();
        assertArrayEquals(MEAN, s.face(), TOL);
    }

    @Test
    void coefficientsAreClampedToThreeSdAndNaNIsRefused() {
        ModeSliders s = new ModeSliders(space(), 2);
        s.set(0, 7);
        assertEquals(ModeSliders.LIMIT, s.get(0));
        s.set(1, -7);
        assertEquals(-ModeSliders.LIMIT, s.get(1));
        assertThrows(IllegalArgumentException.class, () -> s.set(0, Double.NaN));
    }

    @Test
    void aRegionalSliderFadesItsModeInAndAddsToTheGlobalOnes() throws java.io.IOException {
        ReferenceModel ref = ReferenceModel.embedded();
        List<double[]> faces = new PopulationSampler(TargetLibrary.embedded(), ref.mesh().positions())
                .sampleAligned(PopulationSampler.Config.defaults().withCount(8).withSeed(3), ref);
        FaceSpace fs = FaceSpace.build(faces, ref, PcaBuilder.DEFAULT_KEEP);
        ModeSliders s = new ModeSliders(fs, ref, Integer.MAX_VALUE);
        assertEquals(fs.global().modeCount(), s.count(), "a slider per global mode");
        PcaSpace nose = fs.region(FaceRegion.NOSE);
        assertEquals(nose.modeCount(), s.count(FaceRegion.NOSE), "a slider per nose mode");
        s.set(0, 1);
        double[] global = s.face().clone();
        s.select(FaceRegion.NOSE);
        assertEquals(nose.modeCount(), s.count());
        assertEquals(0.0, s.get(0), "each level has its own values");
        s.set(0, 2);
        double[] both = s.face();
        double[] w = ref.regionWeights(FaceRegion.NOSE);
        int[] vs = nose.vertices();
        boolean[] in = new boolean[ref.mesh().vertexCount()];
        for (int i = 0; i < vs.length; i++) {
            in[vs[i]] = true;
            for (int c = 0; c < 3; c++) {
                double expected = global[3 * vs[i] + c] + w[i] * 2 * Math.sqrt(nose.variance(0)) * nose.mode(0, 3 * i + c);
                assertEquals(expected, both[3 * vs[i] + c], TOL, "support vertex " + vs[i]);
            }
        }
        for (int v = 0; v < in.length; v++) {
            if (in[v]) continue;
            for (int c = 0; c < 3; c++) assertEquals(global[3 * v + c], both[3 * v + c], 0.0, "vertex " + v + " off the nose's support");
        }
        s.reset();
        assertTrue(s.atMean());
        assertArrayEquals(fs.meanFace(), s.face(), TOL);
    }
}
