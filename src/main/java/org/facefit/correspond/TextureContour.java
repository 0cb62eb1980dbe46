package org.facefit.correspond;

import java.util.List;

/**
 * The texture contour that goes with a {@link ContourPath}, interpolated by arc length (the paper's
 * §4.3: "the other points on the texture contour are obtained by interpolation based on the known
 * feature points").
 *
 * <p>Chain vertex k lies in the segment from feature point a to feature point b = a + 1 (mod #P when
 * closed) at 3D arc-length fraction t of that segment; its texture point is placed at the same
 * fraction of the straight texture segment: {@code T_k = (1 - t)·T_a + t·T_b}. So every texture
 * contour point is a linear combination of two texture feature points, with weights that depend on
 * the mesh only. The weights are exposed ({@link #featureA}, {@link #weightA}, …) so that a mapping
 * can write UV = M·T with M independent of T.
 *
 * <p>Feature point j is the j-th point the {@link ContourPath} was built through; for a
 * {@link FeatureContour} (via {@link ContourPath#of}) that is the correspondence {@code ids().get(j)}.
 *
 * <p>Calling order: 1. {@link #of(ContourPath)} (mesh-side weights) 2. {@link #points} for any set
 * of texture feature points, as often as they move.
 */
public final class TextureContour {
    private final int[] vertices;
    private final int[] featureA, featureB;
    private final double[] weightB;
    private final int featureCount;

    private TextureContour(int[] vertices, int[] a, int[] b, double[] wb, int featureCount) {
        this.vertices = vertices;
        this.featureA = a;
        this.featureB = b;
        this.weightB = wb;
        this.featureCount = featureCount;
    }

    /** The interpolation weights of the chain vertices of {@code path}. */
    public static TextureContour of(ContourPath path) {
        int c = path.size(), p = path.featureCount();
        int[] a = new int[c], b = new int[c];
        double[] wb = new double[c];
        for (int k = 0; k < c; k++) {
            double s = path.segmentParameter(k);
            int j = (int) Math.floor(s);
            double t = s - j;
            if (j >= p - 1 && !path.isClosed()) { // the last feature point of an open contour
                j = p - 2;
                t = 1;
            }
            a[k] = j;
            b[k] = (j + 1) % p;
            wb[k] = t;
        }
        return new TextureContour(path.vertices(), a, b, wb, p);
    }

    /** Number of contour points #C (one per chain vertex). */
    public int size() { return vertices.length; }
    /** Number of feature points #P. */
    public int featureCount() { return featureCount; }
    /** The mesh vertex of contour point k. */
    public int vertex(int k) { return vertices[k]; }
    /** The first feature point (index into the contour's feature points) contour point k depends on. */
    public int featureA(int k) { return featureA[k]; }
    /** The second feature point contour point k depends on. */
    public int featureB(int k) { return featureB[k]; }
    /** Weight 1 - t of feature point {@link #featureA(int)}. */
    public double weightA(int k) { return 1 - weightB[k]; }
    /** Weight t of feature point {@link #featureB(int)}. */
    public double weightB(int k) { return weightB[k]; }

    /**
     * The dense #C by #P weight matrix W with T_contour = W · T_features (rows sum to 1, at most
     * two non-zeros per row).
     */
    public double[][] weightMatrix() {
        double[][] w = new double[vertices.length][featureCount];
        for (int k = 0; k < vertices.length; k++) {
            w[k][featureA[k]] += weightA(k);
            w[k][featureB[k]] += weightB(k);
        }
        return w;
    }

    /** The texture contour point k for the given texture feature points (#P, in contour order). */
    public TexturePoint point(int k, List<TexturePoint> features) {
        return features.get(featureA[k]).lerp(features.get(featureB[k]), weightB[k]);
    }

    /** All #C texture contour points of a feature contour (its correspondences' texture points in contour order). */
    public double[] points(FeatureContour contour, Correspondences all) {
        return points(contour.resolve(all).stream().map(Correspondence::texture).toList());
    }

    /** All #C texture contour points, flat x0 y0 x1 y1 …, in texture pixels. */
    public double[] points(List<TexturePoint> features) {
        if (features.size() != featureCount) throw new IllegalArgumentException(features.size() + " texture feature points for "
                + featureCount + " mesh feature points");
        double[] out = new double[2 * vertices.length];
        for (int k = 0; k < vertices.length; k++) {
            TexturePoint q = point(k, features);
            out[2 * k] = q.x();
            out[2 * k + 1] = q.y();
        }
        return out;
    }
}
