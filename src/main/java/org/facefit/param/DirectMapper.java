package org.facefit.param;

import java.util.List;

/**
 * The direct variant, for comparison with {@link BarycentricMapper}: the region's boundary polygons
 * are fixed straight onto the texture contour and the interior solved by the mean-value system
 * ({@link Parameterizer}). Still linear in the texture points, but a change costs a
 * back-substitution, and a non-convex texture contour may fold the interior.
 */
public final class DirectMapper {
    private final Parameterizer parameterizer;
    private final ContourInterpolation interpolation;

    private DirectMapper(Parameterizer p, ContourInterpolation interpolation) {
        this.parameterizer = p;
        this.interpolation = interpolation;
    }

    /**
     * Factors the mean-value system with the polygons' vertices constrained.
     *
     * @param positions #V by 3 mesh positions
     * @param polygons  loops of region vertices, numbered as the interpolation's polygon vertices
     */
    public static DirectMapper precompute(double[] positions, MeshRegion region, List<int[]> polygons, ContourInterpolation interpolation,
            Parameterizer.OrderingKind ordering) {
        return precompute(positions, region, polygons, interpolation, ordering, WeightKind.MEAN_VALUE);
    }

    /**
     * As {@link #precompute(double[], MeshRegion, List, ContourInterpolation, Parameterizer.OrderingKind)} with the interior system's
     * weights.
     */
    public static DirectMapper precompute(double[] positions, MeshRegion region, List<int[]> polygons, ContourInterpolation interpolation,
            Parameterizer.OrderingKind ordering, WeightKind weights) {
        int total = 0;
        for (int[] l : polygons) total += l.length;
        int[] c = new int[total];
        int k = 0;
        for (int[] l : polygons) for (int v : l) c[k++] = v;
        Parameterizer p = new Parameterizer(ordering).weights(weights);
        p.precompute(positions, region, c);
        return new DirectMapper(p, interpolation);
    }

    /** Writes the region's UVs (#V by 2) for #controls by 2 texture points. */
    public void map(double[] controlPoints, double[] uv) {
        parameterizer.solve(interpolation.apply(controlPoints), uv);
    }

    public Parameterizer parameterizer() { return parameterizer; }
}
