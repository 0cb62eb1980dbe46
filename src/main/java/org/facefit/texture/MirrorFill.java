package org.facefit.texture;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.facefit.mesh.Mesh;

/**
 * A turned face's hidden side from its visible side, through the head's left/right symmetry: each texel of a
 * rest-of-head triangle that the photo shows turned away from the camera, while its mirror point across the head's
 * symmetry plane faces the camera clearly better, takes the texture at that mirror point (the mirror triangle's UVs
 * at the same barycentric coordinates, sampled bilinearly), blended in by a weight that rises smoothly across a
 * band of visibility so the two sides join without a seam.
 *
 * <ul>
 *   <li>Mirror: vertex i's mirror is the vertex nearest (−x, y, z) of it (the head's symmetry plane x = 0, +x
 *       the character's left), accepted within {@link #MIRROR_TOLERANCE} of the mean edge length; on the generic
 *       head this agrees with MakeHuman's {@code hm08.mirror} table (tested).</li>
 *   <li>Camera: the affine camera of the photo fitted to the face region ({@link AffineCamera}); its viewing
 *       direction d gives each vertex's visibility n·d (the cosine between its normal and the direction to the
 *       camera), interpolated over a triangle by the texel's barycentric coordinates: e at the texel, e′ at its
 *       mirror point.</li>
 *   <li>Weight of the mirror: w = (1 − ramp(e; {@link #HIDDEN_VISIBILITY} ∓ {@link #FEATHER}))
 *       · ramp(e′ − e; {@link #MARGIN} ∓ {@link #FEATHER}), ramp(x; lo, hi) rising linearly from 0 at lo to 1 at
 *       hi, times ramp(e′; {@link HeadReprojection#MIN_VISIBILITY}, {@link HeadReprojection#FULL_VISIBILITY}): the
 *       mirror point must be one the photo shows (where it is not, both sides hold fills and nothing is gained).
 *       For a frontal face both sides are equally turned away (e′ = e) and nothing changes.</li>
 *   <li>Exposure: the two sides of a turned face are lit differently. In the band's half that the photo
 *       shows in full (0 &lt; w &lt; 1 and e ≥ {@link #HIDDEN_VISIBILITY}, where the texel's own colour is the
 *       camera's, {@link HeadReprojection#FULL_VISIBILITY}), the mean luma is measured on either side; the
 *       mirror samples of the first image are scaled by the ratio (own / mirror, within 1/{@link #MAX_GAIN} …
 *       {@link #MAX_GAIN}; one gain for the three channels) so their mean matches the own side's across the seam.</li>
 * </ul>
 * The result per texel is (1 − w)·own + w·gain·mirror, with own and mirror both read from the images as they
 * were before this step.
 */
public final class MirrorFill {
    /** Below this visibility (n·d: the surface turned more than 75.5° from the camera) the photo hardly shows it. */
    public static final double HIDDEN_VISIBILITY = 0.25;
    /** The mirror must face the camera at least this much more (n·d), about 12° of turn at the side of the head. */
    public static final double MARGIN = 0.2;
    /** Half-width (in n·d) of the bands over which the mirror's weight rises, about 6° of surface turn each side. */
    public static final double FEATHER = 0.1;
    /** The exposure gain of the mirror samples stays within 1/MAX_GAIN … MAX_GAIN. */
    public static final double MAX_GAIN = 1.6;
    /** Fewer band texels than this: the exposure is not matched (gain 1). */
    public static final int MIN_BAND_TEXELS = 32;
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
     * Blends into every image of {@code images} the mirror point's texture over the hidden rest-of-head texels (see
     * the class comment; never into {@code guard} pixels); the first image's mirror samples are exposure-matched, the
     * others (grey levels carried along, such as a background share) are blended with the same weights as they are.
     * Returns W·H, true where a pixel took some of its mirror.
     *
     * @param isFace  per triangle: part of the face region (never hidden here: the face shows the photo)
     * @param normals #V by 3 vertex normals
     * @param view    the viewing direction ({@link #viewDirection})
     */
    public static boolean[] apply(int[][] images, int w, int h, Mesh mesh, double[] uv, boolean[] isFace, boolean[] guard,
                                  int[] mirror, double[] normals, double[] view) {
        int n = w * h, nv = mesh.vertexCount();
        double[] vis = new double[nv];
        for (int v = 0; v < nv; v++) vis[v] = dot(normals, v, view);
        float[] weight = new float[n];
        java.util.Arrays.fill(weight, Float.NaN);
        int[][] sample = new int[images.length][n];
        boolean[] inBand = new boolean[n];
        int[] tris = mesh.triangles();
        for (int t = 0; t < tris.length / 3; t++) {
            if (isFace[t]) continue;
            int a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
            int ma = mirror[a], mb = mirror[b], mc = mirror[c];
            if (ma < 0 || mb < 0 || mc < 0) continue;
            // each factor of the weight is a ramp of a quantity linear over the triangle: 0 at its three corners, 0 inside
            if (Math.min(vis[a], Math.min(vis[b], vis[c])) >= HIDDEN_VISIBILITY + FEATHER) continue;
            if (Math.max(vis[ma] - vis[a], Math.max(vis[mb] - vis[b], vis[mc] - vis[c])) <= MARGIN - FEATHER) continue;
            if (Math.max(vis[ma], Math.max(vis[mb], vis[mc])) <= HeadReprojection.MIN_VISIBILITY) continue;
            UvRaster.triangle(uv, tris, t, w, h, (x, y, b0, b1, b2) -> {
                int i = y * w + x;
                if (guard[i]) return;
                double own = b0 * vis[a] + b1 * vis[b] + b2 * vis[c];
                double other = b0 * vis[ma] + b1 * vis[mb] + b2 * vis[mc];
                double wt = (1 - ramp(own, HIDDEN_VISIBILITY - FEATHER, HIDDEN_VISIBILITY + FEATHER))
                        * ramp(other - own, MARGIN - FEATHER, MARGIN + FEATHER)
                        * ramp(other, HeadReprojection.MIN_VISIBILITY, HeadReprojection.FULL_VISIBILITY);
                if (wt <= 0) return;
                double su = (b0 * uv[2 * ma] + b1 * uv[2 * mb] + b2 * uv[2 * mc]) * w - 0.5;
                double sv = (1 - (b0 * uv[2 * ma + 1] + b1 * uv[2 * mb + 1] + b2 * uv[2 * mc + 1])) * h - 0.5;
                if (!(su >= -0.5 && sv >= -0.5 && su <= w - 0.5 && sv <= h - 0.5)) return;
                for (int k = 0; k < images.length; k++) sample[k][i] = bilinear(images[k], w, h, su, sv);
                weight[i] = (float) wt;
                inBand[i] = wt < 1 && own >= HIDDEN_VISIBILITY;
            });
        }
        double[] gain = gain(images[0], sample[0], inBand);
        boolean[] copied = new boolean[n];
        for (int i = 0; i < n; i++) {
            if (Float.isNaN(weight[i])) continue;
            copied[i] = true;
            images[0][i] = HeadReprojection.mix(images[0][i], scale(sample[0][i], gain), weight[i]);
            for (int k = 1; k < images.length; k++) images[k][i] = HeadReprojection.mix(images[k][i], sample[k][i], weight[i]);
        }
        return copied;
    }

    /**
     * The exposure gain, the same for the three colour channels: the ratio of the own texels' mean luma
     * (Rec. 601: 0.299 R + 0.587 G + 0.114 B) to the mirror samples' over the band texels {@code band}, within
     * 1/{@link #MAX_GAIN} … {@link #MAX_GAIN}; 1 with fewer than {@link #MIN_BAND_TEXELS} band texels. One gain
     * for all channels: the band holds different things on the two sides (hair beside skin), and per-channel
     * ratios of different things tint the mirrored side.
     */
    static double[] gain(int[] own, int[] mirrored, boolean[] band) {
        double so = 0, sm = 0;
        int count = 0;
        for (int i = 0; i < own.length; i++) {
            if (!band[i]) continue;
            count++;
            so += SkinStatistics.luma(own[i]);
            sm += SkinStatistics.luma(mirrored[i]);
        }
        double g = count < MIN_BAND_TEXELS || !(sm > 0) ? 1 : Math.max(1 / MAX_GAIN, Math.min(MAX_GAIN, so / sm));
        return new double[] {g, g, g};
    }

    /** The colour channels of an ARGB colour times {@code gain} (b, g, r), clamped to 0–255; alpha kept. */
    static int scale(int argb, double[] gain) {
        int out = argb & 0xFF000000;
        for (int ch = 0; ch < 3; ch++) {
            int c = (int) Math.round(((argb >>> (8 * ch)) & 255) * gain[ch]);
            out |= Math.max(0, Math.min(255, c)) << (8 * ch);
        }
        return out;
    }

    /** Bilinear sample of a W·H ARGB image at (x, y), pixel centres at integers, clamped to the image. */
    static int bilinear(int[] img, int w, int h, double x, double y) {
        double cx = Math.max(0, Math.min(w - 1, x)), cy = Math.max(0, Math.min(h - 1, y));
        int x0 = (int) Math.floor(cx), y0 = (int) Math.floor(cy);
        int x1 = Math.min(x0 + 1, w - 1), y1 = Math.min(y0 + 1, h - 1);
        double fx = cx - x0, fy = cy - y0;
        int p00 = img[y0 * w + x0], p10 = img[y0 * w + x1], p01 = img[y1 * w + x0], p11 = img[y1 * w + x1];
        int out = 0;
        for (int shift = 0; shift < 32; shift += 8) {
            double top = ((p00 >>> shift) & 255) * (1 - fx) + ((p10 >>> shift) & 255) * fx;
            double bottom = ((p01 >>> shift) & 255) * (1 - fx) + ((p11 >>> shift) & 255) * fx;
            out |= ((int) Math.round(top * (1 - fy) + bottom * fy) & 255) << shift;
        }
        return out;
    }

    private static double ramp(double x, double lo, double hi) {
        return x <= lo ? 0 : x >= hi ? 1 : (x - lo) / (hi - lo);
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
