package org.facefit.param;

import java.util.Locale;

/**
 * Which convex-combination weights a flattening uses (the project's {@code mapping.parameterization};
 * docs/project-format.md). All three give an embedding for a convex boundary (Tutte 1963, Floater
 * 2003 Thm.): every row is a convex combination of the neighbours.
 */
public enum WeightKind {
    /**
     * Floater 1997, "Parametrization and smooth approximation of surface triangulations" (CAGD 14) — the FaceFit paper's §4.3;
     * {@link ShapePreservingWeights}.
     */
    SHAPE_PRESERVING("shape-preserving"),
    /** Floater 2003, "Mean value coordinates" (CAGD 20), Eq. 5; {@link MeanValueWeights}. */
    MEAN_VALUE("mean-value"),
    /** Tutte 1963, barycentric embedding: every neighbour weighs 1; {@link UniformWeights}. */
    UNIFORM("uniform");

    private final String projectName;

    WeightKind(String projectName) { this.projectName = projectName; }

    /** The name in a project file ({@code "shape-preserving"}, {@code "mean-value"}, {@code "uniform"}). */
    public String projectName() { return projectName; }

    /** The kind of a project-file name. */
    public static WeightKind ofProjectName(String name) {
        for (WeightKind k : values()) if (k.projectName.equals(name)) return k;
        throw new IllegalArgumentException("unknown parameterization \"" + name + "\" (known: shape-preserving, mean-value, uniform)");
    }

    @Override public String toString() { return projectName.toLowerCase(Locale.ROOT); }

    /** Weights of this kind for the given rows (see {@link OneRingWeights}). */
    public OneRingWeights create(double[] positions, int[] triangles, int vertexCount, int[] rows) {
        return switch (this) {
            case SHAPE_PRESERVING -> new ShapePreservingWeights(positions, triangles, vertexCount, rows);
            case MEAN_VALUE -> new MeanValueWeights(positions, triangles, vertexCount, rows);
            case UNIFORM -> new UniformWeights(positions, triangles, vertexCount, rows);
        };
    }
}
