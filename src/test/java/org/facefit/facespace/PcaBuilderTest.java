package org.facefit.facespace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.IntStream;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.CommonOps_DDRM;
import org.junit.jupiter.api.Test;

class PcaBuilderTest {
    /** Round-off of the SVDs on the data sizes below. */
    private static final double ROUND_OFF = 1e-9;

    /**
     * Orthonormal generating modes and coefficient columns that are exactly uncorrelated with exactly
     * the given sample variances (Walsh ±1 patterns), so the PCA must return them to round-off.
     */
    static List<double[]> synthetic(int n, int vertices, double[][] modes, double[] variances, double[] mean) {
        List<double[]> faces = new ArrayList<>();
        for (int f = 0; f < n; f++) {
            double[] p = mean.clone();
            for (int m = 0; m < modes.length; m++) {
                double walsh = Integer.bitCount(f & (1 << m)) % 2 == 0 ? 1 : -1;
                double c = walsh * Math.sqrt(variances[m] * (n - 1) / n);
                for (int j = 0; j < p.length; j++) p[j] += c * modes[m][j];
            }
            faces.add(p);
        }
        return faces;
    }

    static double[][] orthonormal(int k, int d, long seed) {
        Random r = new Random(seed);
        double[][] u = new double[k][d];
        for (int i = 0; i < k; i++) {
            for (int j = 0; j < d; j++) u[i][j] = r.nextGaussian();
            for (int p = 0; p < i; p++) {
                double dot = 0;
                for (int j = 0; j < d; j++) dot += u[i][j] * u[p][j];
                for (int j = 0; j < d; j++) u[i][j] -= dot * u[p][j];
            }
            double norm = 0;
            for (int j = 0; j < d; j++) norm += u[i][j] * u[i][j];
            for (int j = 0; j < d; j++) u[i][j] /= Math.sqrt(norm);
        }
        return u;
    }

    private static void assertRecovers(int n, int vertices) {
        int d = 3 * vertices;
        double[] variances = {9, 4, 1};
        double[][] modes = orthonormal(3, d, 7);
        double[] mean = new Random(3).doubles(d).toArray();
        List<double[]> faces = synthetic(n, vertices, modes, variances, mean);
        PcaSpace s = PcaBuilder.build(faces, IntStream.range(0, vertices).toArray(), 1.0);
        assertEquals(3, s.modeCount(), "modes kept");
        for (int m = 0; m < 3; m++) {
            assertEquals(variances[m], s.variance(m), ROUND_OFF * variances[0], "variance " + m);
            double dot = 0;
            for (int j = 0; j < d; j++) dot += s.mode(m, j) * modes[m][j];
            assertEquals(1, Math.abs(dot), ROUND_OFF, "mode " + m + " is the generating one up to sign");
        }
        for (int j = 0; j < d; j++) assertEquals(mean[j], s.mean(j), ROUND_OFF);
        assertEquals(14, s.totalVariance(), ROUND_OFF);
        assertEquals(13.0 / 14, s.explained(2), ROUND_OFF);
        // 98 % needs all three; 90 % only two
        assertEquals(3, PcaBuilder.build(faces, IntStream.range(0, vertices).toArray(), 0.98).modeCount());
        assertEquals(2, PcaBuilder.build(faces, IntStream.range(0, vertices).toArray(), 0.90).modeCount());
    }

    @Test
    void gramPathRecoversGeneratingModesAndVariances() {
        assertRecovers(16, 40);
    }

    @Test
    void covariancePathRecoversGeneratingModesAndVariances() {
        assertRecovers(64, 5);
    }

    @Test
    void memberReconstructsToRoundOffWithAllModes() {
        Random r = new Random(11);
        int vertices = 50, n = 20;
        List<double[]> faces = new ArrayList<>();
        for (int f = 0; f < n; f++) faces.add(r.doubles(3 * vertices).toArray());
        PcaSpace s = PcaBuilder.build(faces, IntStream.range(0, vertices).toArray(), 1.0);
        assertEquals(n - 1, s.modeCount());
        for (double[] face : faces) {
            double[] err = s.reconstructionError(face);
            assertTrue(err[1] < ROUND_OFF, "max error " + err[1]);
        }
    }

    @Test
    void regionalProjectionChangesOnlyTheRegion() {
        Random r = new Random(5);
        int vertices = 30;
        List<double[]> faces = new ArrayList<>();
        for (int f = 0; f < 12; f++) faces.add(r.doubles(3 * vertices).toArray());
        int[] region = {2, 3, 5, 7, 11, 13};
        PcaSpace s = PcaBuilder.build(faces, region, 0.5);
        double[] other = r.doubles(3 * vertices).toArray();
        double[] projected = s.projectFace(other);
        boolean changed = false;
        for (int v = 0; v < vertices; v++) {
            boolean inRegion = false;
            for (int x : region) inRegion |= x == v;
            for (int c = 0; c < 3; c++) {
                if (!inRegion) assertEquals(other[3 * v + c], projected[3 * v + c], 0.0, "vertex " + v + " outside the region moved");
                else changed |= other[3 * v + c] != projected[3 * v + c];
            }
        }
        assertTrue(changed, "the region moved");
    }

    @Test
    void gramMatrixEqualsXTimesXTransposed() {
        Random r = new Random(4);
        for (int d : new int[] {1, 3, 4, 13}) {
            DMatrixRMaj x = new DMatrixRMaj(7, d);
            for (int i = 0; i < x.data.length; i++) x.data[i] = r.nextGaussian();
            DMatrixRMaj expected = new DMatrixRMaj(7, 7);
            CommonOps_DDRM.multTransB(x, x, expected);
            DMatrixRMaj g = PcaBuilder.gram(x);
            for (int i = 0; i < 49; i++) assertEquals(expected.data[i], g.data[i], 1e-12, "d = " + d + ", entry " + i);
        }
    }

    @Test
    void overlappingSetsBuiltTogetherEqualTheirSeparateBuilds() {
        Random r = new Random(17);
        int vertices = 60, n = 15;
        List<double[]> faces = new ArrayList<>();
        for (int f = 0; f < n; f++) faces.add(r.doubles(3 * vertices).toArray());
        int[][] sets = {IntStream.range(0, vertices).toArray(), IntStream.range(0, 30).toArray(), IntStream.range(20, 50).toArray(),
            {1, 2}};
        PcaSpace[] together = PcaBuilder.buildAll(faces, sets, 0.9);
        for (int s = 0; s < sets.length; s++) {
            PcaSpace alone = PcaBuilder.build(faces, sets[s], 0.9);
            assertEquals(alone.modeCount(), together[s].modeCount(), "set " + s + " modes");
            for (int i = 0; i < alone.modeCount(); i++) {
                assertEquals(alone.variance(i), together[s].variance(i), ROUND_OFF, "set " + s + " variance " + i);
                double dot = 0;
                for (int j = 0; j < 3 * sets[s].length; j++) dot += alone.mode(i, j) * together[s].mode(i, j);
                assertEquals(1.0, Math.abs(dot), 1e-9, "set " + s + " mode " + i + " (up to sign)");
            }
            assertEquals(alone.totalVariance(), together[s].totalVariance(), ROUND_OFF, "set " + s + " total");
        }
    }
}
