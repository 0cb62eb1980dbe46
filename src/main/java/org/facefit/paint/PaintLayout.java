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
 *
 * <p>A crafted face gets the layout moved with its shape, so that the target portrait B is the portrait of the crafted
 * face (paper 001 §4, Fig. 3: "a target 3D portrait"), its curves where the crafted face has them: each UV moves by its
 * vertex's displacement from the standard face seen from the front, (dx, dy), through the affine map that fits the
 * standard face's front view to the layout on the components' vertices (least squares). The standard face keeps the
 * layout as it is.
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
    /** The standard face's positions, the vertex of each texture coordinate, and front view (x, y) to layout (u, v). */
    private double[] standard;
    private int[] uvVertex;
    private final double[] front = new double[4];

    private PaintLayout(double[] matrix, double cu, double cv, double scale, double[] uv, int[] corners, double eyeUv) {
        this.matrix = matrix;
        this.cu = cu;
        this.cv = cv;
        this.scale = scale;
        this.uv = uv;
        this.corners = corners;
        this.eyeDistanceUv = eyeUv;
    }

    /**
     * Fits (u, v) − mean ≈ F · ((x, y) − mean) over the component vertices {@code use} by least squares (the 2 × 2
     * normal equations, solved in closed form).
     */
    private void fitFront(double[] pos, double[] vuv, boolean[] use) {
        double mx = 0, my = 0, mu = 0, mv = 0;
        int n = 0;
        for (int v = 0; v < use.length; v++) {
            if (!use[v]) continue;
            mx += pos[3 * v];
            my += pos[3 * v + 1];
            mu += vuv[2 * v];
            mv += vuv[2 * v + 1];
            n++;
        }
        mx /= n;
        my /= n;
        mu /= n;
        mv /= n;
        double sxx = 0, sxy = 0, syy = 0, sux = 0, suy = 0, svx = 0, svy = 0;
        for (int v = 0; v < use.length; v++) {
            if (!use[v]) continue;
            double x = pos[3 * v] - mx, y = pos[3 * v + 1] - my, u = vuv[2 * v] - mu, w = vuv[2 * v + 1] - mv;
            sxx += x * x;
            sxy += x * y;
            syy += y * y;
            sux += u * x;
            suy += u * y;
            svx += w * x;
            svy += w * y;
        }
        double det = sxx * syy - sxy * sxy;
        if (!(Math.abs(det) > 0)) throw new IllegalStateException("the reference face's components lie on a line seen from the front");
        front[0] = (sux * syy - suy * sxy) / det;
        front[1] = (suy * sxx - sux * sxy) / det;
        front[2] = (svx * syy - svy * sxy) / det;
        front[3] = (svy * sxx - svx * sxy) / det;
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
        PaintLayout layout = new PaintLayout(mat, proto.cu, proto.cv, scale, out, corner.clone(), eye);
        double[] layoutVertexUv = new double[vuv.length];
        boolean[] use = new boolean[m.vertexCount()];
        for (int v = 0; v < m.vertexCount(); v++) {
            proto.map(vuv[2 * v], vuv[2 * v + 1], p);
            layoutVertexUv[2 * v] = p[0];
            layoutVertexUv[2 * v + 1] = p[1];
            use[v] = vertexLabels[v] >= 0
                    && Math.hypot(vuv[2 * v] - vuv[2 * tip], vuv[2 * v + 1] - vuv[2 * tip + 1]) <= reach;
        }
        layout.standard = m.positions().clone();
        layout.uvVertex = new int[tc.length / 2];
        java.util.Arrays.fill(layout.uvVertex, -1);
        for (int k = 0; k < tris.length; k++) layout.uvVertex[corner[k]] = tris[k];
        layout.fitFront(layout.standard, layoutVertexUv, use);
        return layout;
    }

    /** The front view's (x, y) to layout (u, v) map, row-major 2 × 2 (texture widths per mesh unit). */
    public double[] frontMap() { return front.clone(); }

    /** The layout's UVs for {@code face}: moved by its front-view displacement from the standard face. */
    private double[] uvFor(Mesh face) {
        double[] c = uv.clone();
        double[] pos = face.positions();
        if (pos.length != standard.length || java.util.Arrays.equals(pos, standard)) return c;
        for (int i = 0; i < uvVertex.length; i++) {
            int v = uvVertex[i];
            if (v < 0) continue;
            double dx = pos[3 * v] - standard[3 * v], dy = pos[3 * v + 1] - standard[3 * v + 1];
            c[2 * i] += front[0] * dx + front[1] * dy;
            c[2 * i + 1] += front[2] * dx + front[3] * dy;
        }
        return c;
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
     * A copy of {@code face} (the reference topology) carrying the paint layout's UVs for it (moved with a crafted
     * face's shape), clamped to [0, 1]², in place of its own.
     */
    public Mesh apply(Mesh face) {
        Mesh out = face.copy();
        double[] c = uvFor(face);
        for (int i = 0; i < c.length; i++) c[i] = Math.max(0, Math.min(1, c[i]));
        out.setTexCoords(c, corners.clone());
        return out;
    }

    /** A copy of {@code face} with the layout's unclamped UVs, for rasterising. */
    Mesh unclamped(Mesh face) {
        Mesh out = face.copy();
        out.setTexCoords(uvFor(face), corners.clone());
        return out;
    }
}
