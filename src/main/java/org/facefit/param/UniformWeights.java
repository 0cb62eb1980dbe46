package org.facefit.param;

import java.util.Arrays;

/**
 * Uniform weights (Tutte 1963, "How to draw a graph"): every neighbour of a vertex weighs 1, so a
 * free vertex sits at the centroid of its neighbours. Ignores the geometry, hence does not
 * reproduce linear functions on an irregular planar mesh (unlike {@link MeanValueWeights} and
 * {@link ShapePreservingWeights}).
 */
public final class UniformWeights extends OneRingWeights {
    public UniformWeights(double[] positions, int[] triangles, int vertexCount, int[] rows) {
        super(triangles, vertexCount, rows);
        recomputeAll(positions);
    }

    @Override public WeightKind kind() { return WeightKind.UNIFORM; }

    @Override
    protected void computeRow(double[] p, int r) {
        Arrays.fill(weight, rowStart(r), rowStart(r + 1), 1.0);
    }
}
