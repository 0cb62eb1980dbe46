package org.facefit.texture;

import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.CommonOps_DDRM;

/**
 * The affine camera of a photo mapping: [px py]ᵀ = A·[x y z 1]ᵀ in texture pixels (column, row from the top),
 * fitted by least squares to mesh vertices and their UVs — the weak-perspective model of a portrait taken from a
 * distance (Hartley and Zisserman, Multiple View Geometry, 2nd ed., §6.3.4 "affine cameras"). Its viewing
 * direction (unit, toward the camera) is the cross product of A's first two rows' linear parts, signed so that
 * the fitted vertices' normals face it on average.
 */
public final class AffineCamera {
    /** Relative determinant of the points' covariance below which they count as coplanar ({@link #flat}). */
    static final double FLAT = 1e-9;

    private final double[] row1; // a11 a12 a13 a14: px
    private final double[] row2; // a21 a22 a23 a24: py
    private final double[] view;

    private AffineCamera(double[] row1, double[] row2, double[] view) {
        this.row1 = row1;
        this.row2 = row2;
        this.view = view;
    }

    /**
     * Fits the camera to the vertices {@code fitted} (per vertex) at {@code pos} (#V by 3) and their {@code uv}
     * (#V by 2, OBJ convention, v up) on a {@code w} × {@code h} texture; null with fewer than 4 vertices or a
     * singular fit (the vertices in one plane or line).
     *
     * @param normals #V by 3 vertex normals (they sign the viewing direction)
     */
    public static AffineCamera fit(double[] pos, double[] uv, boolean[] fitted, double[] normals, int w, int h) {
        DMatrixRMaj ata = new DMatrixRMaj(4, 4), atb = new DMatrixRMaj(4, 2);
        int count = 0;
        for (int v = 0; v < fitted.length; v++) {
            if (!fitted[v]) continue;
            double[] row = {pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1};
            double[] b = {uv[2 * v] * w, (1 - uv[2 * v + 1]) * h};
            for (int i = 0; i < 4; i++) {
                for (int j = 0; j < 4; j++) ata.add(i, j, row[i] * row[j]);
                for (int j = 0; j < 2; j++) atb.add(i, j, row[i] * b[j]);
            }
            count++;
        }
        if (count < 4 || flat(ata, count)) return null;
        DMatrixRMaj a = new DMatrixRMaj(4, 2);
        if (!CommonOps_DDRM.solve(ata, atb, a)) return null;
        double[] r1 = {a.get(0, 0), a.get(1, 0), a.get(2, 0), a.get(3, 0)};
        double[] r2 = {a.get(0, 1), a.get(1, 1), a.get(2, 1), a.get(3, 1)};
        for (int i = 0; i < 4; i++) if (!Double.isFinite(r1[i]) || !Double.isFinite(r2[i])) return null;
        double[] d = {r1[1] * r2[2] - r1[2] * r2[1], r1[2] * r2[0] - r1[0] * r2[2], r1[0] * r2[1] - r1[1] * r2[0]};
        double len = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(len > 0)) return null;
        double facing = 0;
        for (int v = 0; v < fitted.length; v++) {
            if (fitted[v]) facing += normals[3 * v] * d[0] + normals[3 * v + 1] * d[1] + normals[3 * v + 2] * d[2];
        }
        double s = (facing < 0 ? -1 : 1) / len;
        return new AffineCamera(r1, r2, new double[] {s * d[0], s * d[1], s * d[2]});
    }

    /**
     * Whether the points behind the normal matrix {@code ata} (Σ [x y z 1]ᵀ[x y z 1] over {@code count} points) lie
     * in a plane or a line: the determinant of their covariance below {@link #FLAT} times the cube of its mean
     * eigenvalue (scale-free), so no third direction is seen and the camera is not determined.
     */
    static boolean flat(DMatrixRMaj ata, int count) {
        double[] mean = {ata.get(0, 3) / count, ata.get(1, 3) / count, ata.get(2, 3) / count};
        DMatrixRMaj cov = new DMatrixRMaj(3, 3);
        for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) cov.set(i, j, ata.get(i, j) / count - mean[i] * mean[j]);
        double trace = cov.get(0, 0) + cov.get(1, 1) + cov.get(2, 2);
        return !(trace > 0) || !(CommonOps_DDRM.det(cov) > FLAT * Math.pow(trace / 3, 3));
    }

    /** Column (pixels) of the image of vertex {@code v} at {@code pos}. */
    public double px(double[] pos, int v) {
        return row1[0] * pos[3 * v] + row1[1] * pos[3 * v + 1] + row1[2] * pos[3 * v + 2] + row1[3];
    }

    /** Row (pixels, from the top) of the image of vertex {@code v} at {@code pos}. */
    public double py(double[] pos, int v) {
        return row2[0] * pos[3 * v] + row2[1] * pos[3 * v + 1] + row2[2] * pos[3 * v + 2] + row2[3];
    }

    /** n·d for vertex {@code v}'s normal in {@code normals}: 1 facing the camera, 0 seen edge-on, &lt; 0 turned away. */
    public double visibility(double[] normals, int v) {
        return normals[3 * v] * view[0] + normals[3 * v + 1] * view[1] + normals[3 * v + 2] * view[2];
    }

    /** The viewing direction (unit, toward the camera; a copy). */
    public double[] viewDirection() {
        return view.clone();
    }
}
