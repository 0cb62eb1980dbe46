package org.facefit.facespace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;
import java.util.Locale;
import org.facefit.mesh.MeshTopology;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The widened, overlapping region supports and their fall-off on the reference head: weight 1 on the
 * region, 0 beyond the band, nothing outside the support moves, and every region's first mode at
 * ±3 SD, written back blended onto the mean face, is free of creases.
 */
class RegionSupportTest {
    /**
     * Bound on the crease measure ({@link #crease}) of every region's first mode at ±3 SD. Measured
     * on 12 faces (seed 1), supports → disjoint regions with the four-ring inner fall-off: eyes
     * 0.066 → 0.138, eyebrows 0.064 → 0.205, nose 0.069 → 0.116, mouth 0.070 → 0.148, cheeks
     * 0.081 → 0.327, forehead 0.137 → 0.233, chin 0.139 → 0.605, face border 0.096 → 0.658.
     */
    static final double CREASE = 0.16;
    /** And each region's crease measure at most this share of the disjoint region's with the ring fall-off. */
    static final double CREASE_SHARE = 0.7;

    private static ReferenceModel reference;
    private static MeshTopology topology;
    private static List<double[]> faces;
    private static FaceSpace space;

    @BeforeAll
    static void load() throws IOException {
        reference = ReferenceModel.embedded();
        topology = MeshTopology.of(reference.mesh());
        PopulationSampler s = new PopulationSampler(TargetLibrary.embedded(), reference.mesh().positions());
        faces = s.sampleAligned(PopulationSampler.Config.defaults().withCount(12).withSeed(1), reference);
        space = FaceSpace.build(faces, reference, PcaBuilder.DEFAULT_KEEP);
    }

    @Test
    void supportHoldsTheRegionAndItsBand() {
        for (FaceRegion r : FaceRegion.values()) {
            int[] core = reference.region(r), support = reference.regionSupport(r);
            double[] w = reference.regionWeights(r);
            RegionSupport s = RegionSupport.of(topology, reference.mesh().positions(), core, RegionSupport.band(r));
            double[] d = s.distance();
            assertEquals(support.length, w.length, r + ": one weight per support vertex");
            assertTrue(support.length > core.length, r + ": the support is wider than the region");
            for (int i = 0; i < support.length; i++) {
                boolean own = java.util.Arrays.binarySearch(core, support[i]) >= 0;
                assertEquals(own, d[i] == 0, r + ": vertex " + support[i] + " distance " + d[i]);
                if (own) assertEquals(1.0, w[i], 0.0, r + ": own vertex " + support[i]);
                else assertTrue(w[i] > 0 && w[i] < 1 && d[i] < RegionSupport.band(r), r + ": band vertex " + support[i] + " w " + w[i]);
            }
            assertEquals(support.length, space.region(r).vertexCount(), r + ": the region space covers the support");
        }
        assertEquals(1.0, RegionSupport.weight(0, 1), 0.0);
        assertEquals(0.5, RegionSupport.weight(0.5, 1), 1e-15);
        assertEquals(0.0, RegionSupport.weight(1, 1), 0.0);
    }

    @Test
    void neighbouringSupportsOverlap() {
        int[] mouth = reference.regionSupport(FaceRegion.MOUTH);
        int shared = 0;
        for (int v : reference.region(FaceRegion.CHIN)) if (java.util.Arrays.binarySearch(mouth, v) >= 0) shared++;
        assertTrue(shared > 0, "the mouth's support reaches into the chin");
    }

    @Test
    void firstModesAtThreeSdAreFreeOfCreases() {
        double[] mean = space.meanFace();
        StringBuilder report = new StringBuilder(), failed = new StringBuilder();
        for (FaceRegion r : FaceRegion.values()) {
            PcaSpace s = space.region(r);
            boolean[] in = new boolean[topology.vertexCount()];
            for (int v : s.vertices()) in[v] = true;
            double worst = 0, old = 0;
            PcaSpace disjoint = PcaBuilder.build(faces, reference.region(r), PcaBuilder.DEFAULT_KEEP);
            double[] oldWeights = RegionWeights.of(topology, reference.region(r), RegionWeights.DEFAULT_RINGS);
            for (int sign = -1; sign <= 1; sign += 2) {
                double[] p = mean.clone();
                double[] rec = s.reconstruct(new double[] {sign * 3 * Math.sqrt(s.variance(0))});
                s.blend(rec, reference.regionWeights(r), p);
                for (int v = 0; v < topology.vertexCount(); v++) {
                    if (in[v]) continue;
                    for (int c = 0; c < 3; c++) {
                        assertEquals(mean[3 * v + c], p[3 * v + c], 0.0, r + ": vertex " + v + " off the support moved");
                    }
                }
                worst = Math.max(worst, crease(mean, s.vertices(), rec, reference.regionWeights(r)));
                double[] q = disjoint.reconstruct(new double[] {sign * 3 * Math.sqrt(disjoint.variance(0))});
                old = Math.max(old, crease(mean, disjoint.vertices(), q, oldWeights));
            }
            report.append(String.format(Locale.ROOT, "%s crease %.3f (disjoint region, ring fall-off %.3f)%n", r, worst, old));
            if (!(worst < CREASE && worst < CREASE_SHARE * old)) failed.append(r).append(' ');
        }
        System.out.print(report);
        assertEquals("", failed.toString(), "regions whose mode creases:\n" + report);
    }

    /**
     * What blending adds to the change's second differences: with Δ the full regional change
     * (0 off the covered vertices), w the weights (0 off them) and L the uniform graph Laplacian
     * (L f)_v = f_v − mean of f over v's neighbours, the largest |L(wΔ)_v − w_v (LΔ)_v| over the
     * mesh, as a share of the largest |Δ|. A step or a one-ring fade at the border shows as a large
     * value; a fade over many rings as a small one; the change's own detail cancels.
     */
    static double crease(double[] mean, int[] vertices, double[] subset, double[] weights) {
        int n = topology.vertexCount();
        double[] delta = new double[3 * n], wd = new double[3 * n], w = new double[n];
        double size = 0;
        for (int i = 0; i < vertices.length; i++) {
            int v = vertices[i];
            w[v] = weights[i];
            double s = 0;
            for (int c = 0; c < 3; c++) {
                delta[3 * v + c] = subset[3 * i + c] - mean[3 * v + c];
                wd[3 * v + c] = w[v] * delta[3 * v + c];
                s += delta[3 * v + c] * delta[3 * v + c];
            }
            size = Math.max(size, Math.sqrt(s));
        }
        double worst = 0;
        for (int v = 0; v < n; v++) {
            double e = 0;
            for (int c = 0; c < 3; c++) {
                double x = laplacian(wd, v, c) - w[v] * laplacian(delta, v, c);
                e += x * x;
            }
            worst = Math.max(worst, Math.sqrt(e));
        }
        return worst / size;
    }

    private static double laplacian(double[] f, int v, int c) {
        int deg = topology.degree(v);
        double m = 0;
        for (int k = 0; k < deg; k++) m += f[3 * topology.neighbor(v, k) + c] / deg;
        return f[3 * v + c] - m;
    }
}
