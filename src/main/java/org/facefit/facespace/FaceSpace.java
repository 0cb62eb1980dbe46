package org.facefit.facespace;

import java.util.EnumMap;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.IntStream;

/**
 * The two-level face space of the paper's Fig. 2: a global {@link PcaSpace} over every vertex of the
 * reference head (the top node) and one per {@link FaceRegion} (the bottom nodes), all built from
 * the same faces in the reference topology. Calling order: {@link #build} once (or
 * {@link FaceSpaceIO#read}), then project, reconstruct and sample as often as needed.
 */
public final class FaceSpace {
    private final int vertexCount;
    private final double keepFraction;
    private final PcaSpace global;
    private final EnumMap<FaceRegion, PcaSpace> regions;

    public FaceSpace(int vertexCount, double keepFraction, PcaSpace global, EnumMap<FaceRegion, PcaSpace> regions) {
        if (global.vertexCount() != vertexCount) throw new IllegalArgumentException("the global space must cover every vertex");
        this.vertexCount = vertexCount;
        this.keepFraction = keepFraction;
        this.global = global;
        this.regions = new EnumMap<>(regions);
    }

    /**
     * Builds both levels.
     *
     * @param faces        whole-face flat positions in the reference topology
     * @param reference    gives the regions' vertex sets ({@link ReferenceModel#regionSupport})
     * @param keepFraction share of the variance each space's kept modes explain ({@link PcaBuilder#DEFAULT_KEEP})
     */
    public static FaceSpace build(List<double[]> faces, ReferenceModel reference, double keepFraction) {
        int nv = reference.mesh().vertexCount();
        for (int i = 0; i < faces.size(); i++) {
            if (faces.get(i).length != 3 * nv) {
                throw new IllegalArgumentException("face " + i + " has " + faces.get(i).length / 3 + " vertices, the reference " + nv);
            }
        }
        FaceRegion[] rs = FaceRegion.values();
        int[][] sets = new int[1 + rs.length][];
        sets[0] = IntStream.range(0, nv).toArray();
        for (FaceRegion r : rs) sets[1 + r.ordinal()] = reference.regionSupport(r);
        PcaSpace[] spaces = PcaBuilder.buildAll(faces, sets, keepFraction);
        PcaSpace global = spaces[0];
        EnumMap<FaceRegion, PcaSpace> regions = new EnumMap<>(FaceRegion.class);
        for (FaceRegion r : rs) regions.put(r, spaces[1 + r.ordinal()]);
        return new FaceSpace(nv, keepFraction, global, regions);
    }

    public int vertexCount() { return vertexCount; }

    public double keepFraction() { return keepFraction; }

    /** The global (whole-face) space. */
    public PcaSpace global() { return global; }

    /** A region's space. */
    public PcaSpace region(FaceRegion r) { return regions.get(r); }

    /** The mean face, whole-face positions. */
    public double[] meanFace() {
        double[] p = new double[3 * vertexCount];
        global.scatter(global.reconstruct(new double[0]), p);
        return p;
    }

    /** A random face from the global space: c_i ~ N(0, λ_i) clamped to ±3σ. */
    public double[] sample(long seed) {
        double[] p = new double[3 * vertexCount];
        global.scatter(global.reconstruct(global.sampleCoefficients(new SplittableRandom(seed), 3)), p);
        return p;
    }
}
