package org.facefit.texture;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.facefit.mesh.Mesh;

/**
 * A turned face's hidden side from its visible side, through the head's left/right symmetry: the texels of a
 * rest-of-head triangle that the photo shows turned away from the camera, while its mirror image across the
 * head's symmetry plane faces the camera clearly better, take the texture of that mirror triangle at the same
 * barycentric coordinates.
 *
 * <ul>
 *   <li>Mirror: vertex i's mirror is the vertex nearest (−x, y, z) of it (the head's symmetry plane x = 0, +x
 *       the character's left), accepted within {@link #MIRROR_TOLERANCE} of the mean edge length; on the generic
 *       head this agrees with MakeHuman's {@code hm08.mirror} table (tested).</li>
 *   <li>Camera: the affine camera of the photo fitted to the face region (least squares, [px py]ᵀ = A·[x y z 1]ᵀ
 *       over the face's vertices and their texture points); its viewing direction d is the cross product of A's
 *       two rows, signed so that the face's normals face it. A vertex's visibility is n·d.</li>
 *   <li>A triangle is hidden when its mean visibility is below {@link #HIDDEN_VISIBILITY} and its mirror's is
 *       at least {@link #MARGIN} higher: for a frontal face both sides of the head are equally turned away and
 *       nothing is copied.</li>
 * </ul>
 */
public final class MirrorFill {
    /** Below this visibility (n·d: the surface turned more than 75.5° from the camera) the photo hardly shows it. */
    public static final double HIDDEN_VISIBILITY = 0.25;
    /** The mirror must face the camera at least this much more (n·d), about 12° of turn at the side of the head. */
    public static final double MARGIN = 0.2;
    /** A mirror vertex lies within this fraction of the mean edge length of the reflected position. */
    public static final double MIRROR_TOLERANCE = 0.5;

    private MirrorFill() {
    }

    /** Per vertex its mirror across x = 0, or −1 where no vertex lies near the reflected position. */
    public static int[] mirror(Mesh mesh) {
        double[] p = mesh.positions();
        int nv = mesh.vertexCount();
        int[] tris = mesh.triangles();
        double edge = 0;
        for (int t = 0; t < tris.length; t += 3) {
            for (int c = 0; c < 3; c++) edge += dist(p, tris[t + c], p, 3 * tris[t + (c + 1) % 3]);
        }
        edge /= Math.max(1, tris.length);
        double tol = MIRROR_TOLERANCE * edge, cell = Math.max(tol, 1e-12);
        Map<Long, List<Integer>> grid = new HashMap<>();
        for (int v = 0; v < nv; v++) grid.computeIfAbsent(key(p[3 * v], p[3 * v + 1], p[3 * v + 2], cell), k -> new ArrayList<>()).add(v);
        int[] m = new int[nv];
        double[] q = new double[3];
        for (int v = 0; v < nv; v++) {
            q[0] = -p[3 * v];
            q[1] = p[3 * v + 1];
            q[2] = p[3 * v + 2];
            int best = -1;
            double bd = tol;
            long cx = (long) Math.floor(q[0] / cell), cy = (long) Math.floor(q[1] / cell), cz = (long) Math.floor(q[2] / cell);
            for (long dx = -1; dx <= 1; dx++) for (long dy = -1; dy <= 1; dy++) for (long dz = -1; dz <= 1; dz++) {
                List<Integer> list = grid.get(pack(cx + dx, cy + dy, cz + dz));
                if (list == null) continue;
                for (int u : list) {
                    double d = dist(p, u, q, 0);
                    if (d <= bd) { bd = d; best = u; }
                }
            }
            m[v] = best;
        }
        return m;
    }

    /**
     * The camera's viewing direction (unit, toward the camera) from the face's vertices and their UVs
     * ({@link AffineCamera#fit}), or null when the fit is singular.
     */
    public static double[] viewDirection(double[] pos, double[] uv, boolean[] faceVertex, double[] normals, int w, int h) {
        AffineCamera camera = AffineCamera.fit(pos, uv, faceVertex, normals, w, h);
        return camera == null ? null : camera.viewDirection();
    }

    /**
     * Copies into every image of {@code images} the mirror triangles' texels over the hidden rest-of-head
     * triangles' (not into {@code guard} pixels); returns W·H, true where a pixel was copied.
     *
     * @param isFace  per triangle: part of the face region (never hidden here: the face shows the photo)
     * @param normals #V by 3 vertex normals
     * @param view    the viewing direction ({@link #viewDirection})
     */
    public static boolean[] apply(int[][] images, int w, int h, Mesh mesh, double[] uv, boolean[] isFace, boolean[] guard,
                                  int[] mirror, double[] normals, double[] view) {
        int n = w * h;
        boolean[] copied = new boolean[n];
        int[][] before = new int[images.length][];
        for (int k = 0; k < images.length; k++) before[k] = images[k].clone();
        int[] tris = mesh.triangles();
        for (int t = 0; t < tris.length / 3; t++) {
            if (isFace[t]) continue;
            int a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
            int ma = mirror[a], mb = mirror[b], mc = mirror[c];
            if (ma < 0 || mb < 0 || mc < 0) continue;
            double vis = (dot(normals, a, view) + dot(normals, b, view) + dot(normals, c, view)) / 3;
            double visM = (dot(normals, ma, view) + dot(normals, mb, view) + dot(normals, mc, view)) / 3;
            if (!(vis < HIDDEN_VISIBILITY && visM >= vis + MARGIN)) continue;
            UvRaster.triangle(uv, tris, t, w, h, (x, y, b0, b1, b2) -> {
                int i = y * w + x;
                if (guard[i]) return;
                double su = b0 * uv[2 * ma] + b1 * uv[2 * mb] + b2 * uv[2 * mc];
                double sv = b0 * uv[2 * ma + 1] + b1 * uv[2 * mb + 1] + b2 * uv[2 * mc + 1];
                int sx = (int) Math.floor(su * w), sy = (int) Math.floor((1 - sv) * h);
                if (sx < 0 || sy < 0 || sx >= w || sy >= h) return;
                for (int k = 0; k < images.length; k++) images[k][i] = before[k][sy * w + sx];
                copied[i] = true;
            });
        }
        return copied;
    }

    private static double dot(double[] normals, int v, double[] d) {
        return normals[3 * v] * d[0] + normals[3 * v + 1] * d[1] + normals[3 * v + 2] * d[2];
    }

    private static double dist(double[] p, int v, double[] q, int qo) {
        double dx = p[3 * v] - q[qo], dy = p[3 * v + 1] - q[qo + 1], dz = p[3 * v + 2] - q[qo + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    private static long key(double x, double y, double z, double cell) {
        return pack((long) Math.floor(x / cell), (long) Math.floor(y / cell), (long) Math.floor(z / cell));
    }

    private static long pack(long x, long y, long z) {
        return ((x & 0x1FFFFF) << 42) | ((y & 0x1FFFFF) << 21) | (z & 0x1FFFFF);
    }
}
