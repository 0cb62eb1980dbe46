package org.facefit.param;

import java.util.Arrays;

/**
 * Mean value weights of a triangle mesh (Floater 2003, "Mean value coordinates", CAGD 20, Eq. 5):
 * for vertex i and a neighbour j,
 * {@code w_ij = (tan(α_{i,j-1}/2) + tan(α_ij/2)) / ‖v_j − v_i‖}, where the α are the angles at v_i
 * of the two triangles sharing edge ij; normalised, {@code λ_ij = w_ij / Σ_k w_ik}.
 *
 * <p>Computed per incident triangle, so no ordered one-ring is needed: triangle (i, j, k) with angle
 * α at v_i adds {@code tan(α/2)/‖v_j − v_i‖} to w_ij and {@code tan(α/2)/‖v_k − v_i‖} to w_ik. At a
 * vertex on the boundary this gives the one-sided sum over its triangles. {@code tan(α/2)} is
 * evaluated without trigonometry as {@code ‖a×b‖ / (‖a‖‖b‖ + a·b)}.
 *
 * <p>Rows are built only for the requested vertices (see {@link OneRingWeights}).
 */
public final class MeanValueWeights extends OneRingWeights {
    /**
     * Builds the pattern for the given row vertices over #F by 3 {@code triangles} (ids below
     * {@code vertexCount}) and computes the weights from #V by 3 {@code positions}.
     */
    public MeanValueWeights(double[] positions, int[] triangles, int vertexCount, int[] rows) {
        super(triangles, vertexCount, rows);
        recomputeAll(positions);
    }

    @Override public WeightKind kind() { return WeightKind.MEAN_VALUE; }

    @Override
    protected void computeRow(double[] p, int r) {
        int s = rowStart(r), e = rowStart(r + 1);
        Arrays.fill(weight, s, e, 0.0);
        addMeanValueRow(p, r, s, e);
    }
}
