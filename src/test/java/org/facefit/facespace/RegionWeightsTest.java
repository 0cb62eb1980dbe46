package org.facefit.facespace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.facefit.mesh.MeshTopology;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The ring fall-off inside a disjoint region (the rule of {@link RegionWeights}; the face space
 * itself blends over the wider supports of {@link RegionSupport}, see RegionSupportTest): the
 * blended regional change on the reference head, zero on the border ring and outside the region,
 * and continuous across the border, measured on each region's first mode at +3 SD on the mean face.
 */
class RegionWeightsTest {
    /**
     * Largest jump |Δ_a − Δ_b| over mesh edges with at least one end in the region, blended, as a share
     * of the same for the exact write-back (whose largest jump is its step across the region border),
     * for regions at least {@link #DEEP} rings deep. Measured on 12 faces (seed 1) of the zero-mean
     * population: shares 0.38 to 0.55; of the norm-fitted one (σ 0.3) nose 0.082 → 0.050 (0.61).
     */
    static final double JUMP_SHARE = 0.65;
    /**
     * Regions with fewer rings have no room for a fall-off: CHEEKS, FOREHEAD and CHIN are 2 rings deep,
     * FACE_BORDER 1 (a strip two vertices wide). Their change is still 0 on the border ring and
     * outside, but its largest jump stays about the exact step (CHIN 0.236 → 0.252, FACE_BORDER
     * 0.216 → 0.207, CHEEKS 0.154 → 0.083, FOREHEAD 0.567 → 0.206).
     */
    static final int DEEP = 3;

    private static ReferenceModel reference;
    private static MeshTopology topology;
    private static FaceSpace space;
    private static List<double[]> faces;

    @BeforeAll
    static void load() throws IOException {
        reference = ReferenceModel.embedded();
        topology = MeshTopology.of(reference.mesh());
        PopulationSampler s = new PopulationSampler(TargetLibrary.embedded(), reference.mesh().positions());
        faces = s.sampleAligned(PopulationSampler.Config.defaults().withCount(12).withSeed(1), reference);
        space = FaceSpace.build(faces, reference, PcaBuilder.DEFAULT_KEEP);
    }

    @Test
    void weightsAreZeroOnTheBorderRingAndOneInside() {
        for (FaceRegion r : FaceRegion.values()) {
            int[] region = reference.region(r);
            double[] w = RegionWeights.of(topology, region, RegionWeights.DEFAULT_RINGS);
            int[] ring = RegionWeights.ringNumbers(topology, region);
            boolean interior = false;
            for (int i = 0; i < region.length; i++) {
                assertTrue(w[i] >= 0 && w[i] <= 1, r + " weight " + w[i]);
                if (ring[region[i]] == 0) assertEquals(0.0, w[i], 0.0, r + " border-ring vertex " + region[i]);
                if (ring[region[i]] >= RegionWeights.DEFAULT_RINGS) assertEquals(1.0, w[i], 0.0, r + " interior vertex " + region[i]);
                interior |= w[i] == 1;
            }
            assertTrue(interior, r + " has vertices with the full change");
        }
    }

    @Test
    void unitWeightsGiveTheExactProjectionAndZeroWeightsTheFace() {
        PcaSpace s = space.region(FaceRegion.NOSE);
        double[] face = space.sample(7);
        double[] ones = new double[s.vertexCount()];
        Arrays.fill(ones, 1);
        double[] exact = s.projectFace(face), blended = s.projectFace(face, ones);
        for (int j = 0; j < face.length; j++) assertEquals(exact[j], blended[j], 1e-12, "coordinate " + j);
        double[] same = s.projectFace(face, new double[s.vertexCount()]);
        for (int j = 0; j < face.length; j++) assertEquals(face[j], same[j], 0.0, "coordinate " + j);
    }

    @Test
    void blendedChangeIsZeroOutsideAndOnTheBorderAndContinuous() {
        double[] mean = space.meanFace();
        StringBuilder report = new StringBuilder();
        for (FaceRegion r : FaceRegion.values()) {
            PcaSpace s = PcaBuilder.build(faces, reference.region(r), PcaBuilder.DEFAULT_KEEP);
            double[] rec = s.reconstruct(new double[] {3 * Math.sqrt(s.variance(0))});
            double[] exact = mean.clone(), blended = mean.clone();
            s.scatter(rec, exact);
            s.blend(rec, RegionWeights.of(topology, reference.region(r), RegionWeights.DEFAULT_RINGS), blended);
            int[] ring = RegionWeights.ringNumbers(topology, reference.region(r));
            for (int v = 0; v < topology.vertexCount(); v++) {
                if (ring[v] > 0) continue;
                for (int c = 0; c < 3; c++) {
                    assertEquals(mean[3 * v + c], blended[3 * v + c], 0.0, r + ": vertex " + v + " outside or on the border moved");
                }
            }
            double exactJump = largestJump(mean, exact, ring), blendedJump = largestJump(mean, blended, ring);
            double exactCrossing = largestCrossing(mean, exact, ring);
            int deepest = 0;
            for (int v : reference.region(r)) deepest = Math.max(deepest, ring[v]);
            report.append(String.format(Locale.ROOT, "%s exact %.4f (crossing %.4f) blended %.4f share %.2f, %d rings%n", r,
                    exactJump, exactCrossing, blendedJump, blendedJump / exactJump, deepest));
            assertTrue(exactJump > 0, r + " mode 1 moves the region");
            assertEquals(exactJump, exactCrossing, 1e-12, r + ": the exact change's largest jump is its step at the border");
            assertEquals(0.0, largestCrossing(mean, blended, ring), 0.0, r + ": the blended change steps at the border");
            if (deepest >= DEEP) {
                assertTrue(blendedJump < JUMP_SHARE * exactJump, r + ": blended jump " + blendedJump + " vs exact " + exactJump);
            }
        }
        System.out.print(report);
    }

    /** Largest |Δ_a − Δ_b| over edges with an end in the region (ring ≥ 0), Δ = after − before. */
    private static double largestJump(double[] before, double[] after, int[] ring) {
        double max = 0;
        for (int e = 0; e < topology.edgeCount(); e++) {
            int a = topology.edgeA(e), b = topology.edgeB(e);
            if (ring[a] < 0 && ring[b] < 0) continue;
            max = Math.max(max, jump(before, after, a, b));
        }
        return max;
    }

    /** Largest |Δ_a − Δ_b| over edges from the region to outside it. */
    private static double largestCrossing(double[] before, double[] after, int[] ring) {
        double max = 0;
        for (int e = 0; e < topology.edgeCount(); e++) {
            int a = topology.edgeA(e), b = topology.edgeB(e);
            if ((ring[a] < 0) != (ring[b] < 0)) max = Math.max(max, jump(before, after, a, b));
        }
        return max;
    }

    private static double jump(double[] before, double[] after, int a, int b) {
        double s = 0;
        for (int c = 0; c < 3; c++) {
            double d = (after[3 * a + c] - before[3 * a + c]) - (after[3 * b + c] - before[3 * b + c]);
            s += d * d;
        }
        return Math.sqrt(s);
    }
}
