package org.facefit.paint;

import org.facefit.facespace.ReferenceModel;
import org.facefit.mesh.Mesh;

/**
 * The texture layout the face is painted in: the reference head's own UVs (MakeHuman's body layout, where the face
 * lies on its side in about a fifth of the texture's width), turned upright (forehead up, the character's left on
 * the right, as in a frontal photo) by a quarter-turn or reflection snapped to the axes, and zoomed so that the ten
 * components (those on the face's UV island) with a {@link #BORDER} fill the texture. The map is one affine map of
 * the whole head's UVs: the scalp, ears and neck fall partly outside [0, 1]² and are clamped to the texture's edge,
 * which holds the skin filled in around the face.
 */
public final class PaintLayout {
    /** Border round the components' bounding square, as a fraction of its side. */
    public static final double BORDER = 0.06;
    /**
     * Component vertices further than this many outer-eye distances from the nose tip in UV are left out of the
     * bounding square (the chin's underside is a separate UV island far from the face).
     */
    static final double FACE_REACH = 2.5;

    private final double[] matrix;
    private final double cu;
    private final double cv;
    private final double scale;
    private final double[] uv;
    private final int[] corners;
    private final double eyeDistanceUv;

    private PaintLayout(double[] matrix, double cu, double cv, double scale, double[] uv, int[] corners, double eyeUv) {
        this.matrix = matrix;
        this.cu = cu;
        this.cv = cv;
        this.scale = scale;
        this.uv = uv;
        this.corners = corners;
        this.eyeDistanceUv = eyeUv;
    }

    /** The layout of the reference head, from its UVs and the vertices of its components. */
    public static PaintLayout of(ReferenceModel ref, int[] vertexLabels) {
        Mesh m = ref.mesh();
        double[] tc = m.texCoords();
        int[] corner = m.triangleTexCoords();
        int[] tris = m.triangles();
        double[] vuv = new double[2 * m.vertexCount()];
        for (int k = 0; k < tris.length; k++) {
            vuv[2 * tris[k]] = tc[2 * corner[k]];
            vuv[2 * tris[k] + 1] = tc[2 * corner[k] + 1];
        }
        int n = ref.landmarks().get("n"), gn = ref.landmarks().get("gn");
        int exr = ref.landmarks().get("ex_r"), exl = ref.landmarks().get("ex_l");
        double[] right = snap(vuv[2 * exl] - vuv[2 * exr], vuv[2 * exl + 1] - vuv[2 * exr + 1]);
        double[] up = snap(vuv[2 * n] - vuv[2 * gn], vuv[2 * n + 1] - vuv[2 * gn + 1]);
        double det = right[0] * up[1] - up[0] * right[1];
        if (det == 0) throw new IllegalStateException("the reference UVs put the eyes and the chin on one line");
        double[] mat = {up[1] / det, -up[0] / det, -right[1] / det, right[0] / det};
        int tip = ref.landmarks().get("prn");
        double reach = FACE_REACH * Math.hypot(vuv[2 * exl] - vuv[2 * exr], vuv[2 * exl + 1] - vuv[2 * exr + 1]);
        double u0 = Double.POSITIVE_INFINITY, v0 = Double.POSITIVE_INFINITY, u1 = -u0, v1 = -v0;
        for (int v = 0; v < m.vertexCount(); v++) {
            if (vertexLabels[v] < 0) continue;
            if (Math.hypot(vuv[2 * v] - vuv[2 * tip], vuv[2 * v + 1] - vuv[2 * tip + 1]) > reach) continue;
            double a = mat[0] * vuv[2 * v] + mat[1] * vuv[2 * v + 1], b = mat[2] * vuv[2 * v] + mat[3] * vuv[2 * v + 1];
            u0 = Math.min(u0, a);
            u1 = Math.max(u1, a);
            v0 = Math.min(v0, b);
            v1 = Math.max(v1, b);
        }
        double side = Math.max(u1 - u0, v1 - v0) * (1 + 2 * BORDER);
        double scale = 1 / side;
        double eye = Math.hypot(vuv[2 * exl] - vuv[2 * exr], vuv[2 * exl + 1] - vuv[2 * exr + 1]) * scale;
        PaintLayout proto = new PaintLayout(mat, (u0 + u1) / 2, (v0 + v1) / 2, scale, null, null, eye);
        double[] out = new double[tc.length];
        double[] p = new double[2];
        for (int i = 0; i < tc.length / 2; i++) {
            proto.map(tc[2 * i], tc[2 * i + 1], p);
            out[2 * i] = p[0];
            out[2 * i + 1] = p[1];
        }
        return new PaintLayout(mat, proto.cu, proto.cv, scale, out, corner.clone(), eye);
    }

    private static double[] snap(double x, double y) {
        return Math.abs(x) >= Math.abs(y) ? new double[] {Math.signum(x), 0} : new double[] {0, Math.signum(y)};
    }

    /** Maps a reference UV into the paint layout (unclamped). */
    void map(double u, double v, double[] dest) {
        double a = matrix[0] * u + matrix[1] * v, b = matrix[2] * u + matrix[3] * v;
        dest[0] = (a - cu) * scale + 0.5;
        dest[1] = (b - cv) * scale + 0.5;
    }

    /** The outer eye corners' distance (ex_r to ex_l) in the layout, in texture widths. */
    public double eyeDistance() { return eyeDistanceUv; }

    /**
     * A copy of {@code face} (the reference topology) carrying the paint layout's UVs, clamped to [0, 1]², in
     * place of its own.
     */
    public Mesh apply(Mesh face) {
        Mesh out = face.copy();
        double[] c = uv.clone();
        for (int i = 0; i < c.length; i++) c[i] = Math.max(0, Math.min(1, c[i]));
        out.setTexCoords(c, corners.clone());
        return out;
    }

    /** A copy of {@code face} with the layout's unclamped UVs, for rasterising. */
    Mesh unclamped(Mesh face) {
        Mesh out = face.copy();
        out.setTexCoords(uv.clone(), corners.clone());
        return out;
    }
}
