package org.facefit.texture;

import java.util.PriorityQueue;
import org.facefit.mesh.Mesh;
import org.facefit.param.MeshRegion;

/**
 * The upper rest of the head (forehead above the face border, crown, temples, ears) textured with what the photo
 * shows at the camera's image of each surface point, instead of what lies at its rest-of-head UVs.
 *
 * <p>The rest-of-head UVs ({@code param.RestOfHead}) are a harmonic map of the annulus between the face border and
 * the neck, continuous with the face but blind to the camera: measured on the Biden example, the crown's midline
 * vertex at 8.21 dm (0.44 dm above the face border) has its UV 48 px below its camera image (which lies on the
 * photo's hairline), on the forehead's skin, and the whole strip of forehead between the face border and the
 * hairline is spread over the crown — a bald head on a person with hair. The affine camera of the photo
 * ({@link AffineCamera}, fitted to the face region) puts that vertex at the hairline instead.
 *
 * <p>Per rest-of-head vertex v connected to the face border through rest-of-head edges (so not the rims inside the
 * eye and mouth contours) the source position in the photo is
 * <pre>
 *   s_v = P·X_v + (u_b − P·X_b)·max(0, 1 − d_v / (RESIDUAL_DECAY·R))
 * </pre>
 * with u the UVs in pixels, P the camera, b the face-border vertex nearest v along rest-of-head edges (d_v that edge
 * distance), R the face border's mean 3D radius — so s is continuous with the face at the border (s_b = u_b) and is
 * the camera image a little away from it. The weight w_v = ramp(n·d; {@link #MIN_VISIBILITY},
 * {@link #FULL_VISIBILITY}) · ramp(y − cutY; 0, {@link #CUT_BAND}·R) keeps to the surface the photo shows, above
 * the mouth's cut (below it the jaw and neck keep the skin rule of {@link RestOfHeadFill}). Each pixel a rest-of-head
 * triangle covers (outside the face guard) becomes (1 − w)·its own colour + w·the colour of the pixel at its
 * barycentric s, both from the texture as it was before this step, so a source that an earlier fill replaced
 * (background) brings the fill (the person's hair) with it; the colours are blended, not the positions, since the UV
 * and the camera image of one point can lie far apart (a blend of positions samples whatever lies between). A source
 * outside the image or within {@link #FRAME_PX} of its frame, or one that is photo background left as it is, leaves
 * the pixel alone (it keeps the fill from the person that the earlier steps put there).
 */
public final class HeadReprojection {
    /** Visibility n·d below which the photo is not used for the surface (about 87° from the camera). */
    public static final double MIN_VISIBILITY = 0.05;
    /** Visibility from which the camera image is used in full (about 75.5°, as {@link MirrorFill#HIDDEN_VISIBILITY}). */
    public static final double FULL_VISIBILITY = 0.25;
    /** Edge distance from the face border, in face-border radii, over which the border's camera residual fades out. */
    public static final double RESIDUAL_DECAY = 0.3;
    /** Height above the cut, in face-border radii, over which the weight rises from 0 to 1. */
    public static final double CUT_BAND = 0.2;
    /**
     * Sources within this many pixels of the photo's frame count as off the photo: a surface point imaged on the
     * frame's outermost rows or columns lies, as a rule, beyond where the photo was cut, and the frame's pixels
     * repeated over it would be the streaks of a clamped edge.
     */
    public static final int FRAME_PX = 2;

    /** What {@link #apply} did: pixels changed, and pixels left because their source was off the image or background. */
    public record Result(boolean[] changed, int pixels, int skipped) {
    }

    private HeadReprojection() {
    }

    /**
     * Reprojects into every image of {@code images} (the same source pixel in each) the upper rest of the head (see
     * the class comment); null when the camera cannot be fitted.
     *
     * @param isFace      per triangle: in the face region
     * @param guard       pixels never changed (the face's)
     * @param normals     #V by 3 vertex normals
     * @param cutY        the height of the mouth's cut (mesh units)
     * @param background  pixels of photo background (or null: none known); with {@code replaced}, a source that is
     *                    background and was not replaced by an earlier fill is not used
     * @param replaced    pixels an earlier fill changed (or null)
     * @param direct      per image of {@code images}, the image as the photo has it (or null: sample {@code images});
     *                    a source that is not {@code background} is taken from it, so the camera's image of the hair
     *                    reaches the surface even where a fill replaced that pixel for its own sources
     */
    public static Result apply(int[][] images, int w, int h, Mesh mesh, double[] uv, boolean[] isFace, boolean[] guard,
                               double[] normals, double cutY, boolean[] background, boolean[] replaced, int[][] direct) {
        if (direct != null && direct.length != images.length) throw new IllegalArgumentException("direct has "
                + direct.length + " images, images " + images.length);
        double[] pos = mesh.positions();
        int[] tris = mesh.triangles();
        int nv = mesh.vertexCount(), nt = mesh.triangleCount();
        int faceCount = 0;
        for (boolean b : isFace) if (b) faceCount++;
        int[] faceIds = new int[faceCount];
        for (int t = 0, k = 0; t < nt; t++) if (isFace[t]) faceIds[k++] = t;
        if (faceCount == 0 || faceCount == nt) return null;
        boolean[] faceVertex = OpeningCaps.faceVertices(mesh, faceIds);
        AffineCamera camera = AffineCamera.fit(pos, uv, faceVertex, normals, w, h);
        if (camera == null) return null;
        int[] border = MeshRegion.of(mesh, faceIds).outerLoop(pos);
        double radius = meanRadius(pos, border);
        double[] sx = new double[nv], sy = new double[nv], wt = new double[nv];
        nearestBorder(mesh, isFace, border, pos, (v, b, d) -> {
            double fade = Math.max(0, 1 - d / (RESIDUAL_DECAY * radius));
            double ub = uv[2 * b] * w, vb = (1 - uv[2 * b + 1]) * h;
            double tx = camera.px(pos, v) + fade * (ub - camera.px(pos, b));
            double ty = camera.py(pos, v) + fade * (vb - camera.py(pos, b));
            double weight = ramp(camera.visibility(normals, v), MIN_VISIBILITY, FULL_VISIBILITY)
                    * ramp(pos[3 * v + 1] - cutY, 0, CUT_BAND * radius);
            sx[v] = tx;
            sy[v] = ty;
            wt[v] = weight;
        });
        int n = w * h;
        int[][] before = new int[images.length][];
        for (int k = 0; k < images.length; k++) before[k] = images[k].clone();
        boolean[] changed = new boolean[n];
        int[] counts = new int[2];
        for (int t = 0; t < nt; t++) {
            if (isFace[t]) continue;
            int a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
            if (wt[a] <= 0 && wt[b] <= 0 && wt[c] <= 0) continue;
            UvRaster.triangle(uv, tris, t, w, h, (x, y, b0, b1, b2) -> {
                int i = y * w + x;
                double weight = b0 * wt[a] + b1 * wt[b] + b2 * wt[c];
                if (guard[i] || weight <= 0) return;
                int px = (int) Math.floor(b0 * sx[a] + b1 * sx[b] + b2 * sx[c]);
                int py = (int) Math.floor(b0 * sy[a] + b1 * sy[b] + b2 * sy[c]);
                int from = py * w + px;
                if (px < FRAME_PX || py < FRAME_PX || px >= w - FRAME_PX || py >= h - FRAME_PX
                        || (background != null && background[from] && (replaced == null || !replaced[from]))) {
                    counts[1]++;
                    return;
                }
                boolean fromPhoto = direct != null && background != null && !background[from];
                for (int k = 0; k < images.length; k++) {
                    images[k][i] = mix(before[k][i], fromPhoto ? direct[k][from] : before[k][from], weight);
                }
                if (!changed[i]) counts[0]++;
                changed[i] = true;
            });
        }
        return new Result(changed, counts[0], counts[1]);
    }

    /** (1 − f)·a + f·b per channel of two ARGB colours, rounded. */
    static int mix(int a, int b, double f) {
        if (f >= 1) return b;
        int out = 0;
        for (int shift = 0; shift < 32; shift += 8) {
            int ca = (a >>> shift) & 255, cb = (b >>> shift) & 255;
            out |= ((int) Math.round(ca + f * (cb - ca)) & 255) << shift;
        }
        return out;
    }

    private static double ramp(double x, double lo, double hi) {
        return x <= lo ? 0 : x >= hi ? 1 : (x - lo) / (hi - lo);
    }

    private static double meanRadius(double[] pos, int[] loop) {
        double cx = 0, cy = 0, cz = 0;
        for (int v : loop) { cx += pos[3 * v]; cy += pos[3 * v + 1]; cz += pos[3 * v + 2]; }
        cx /= loop.length;
        cy /= loop.length;
        cz /= loop.length;
        double r = 0;
        for (int v : loop) r += Math.sqrt(sq(pos[3 * v] - cx) + sq(pos[3 * v + 1] - cy) + sq(pos[3 * v + 2] - cz));
        return r / loop.length;
    }

    private static double sq(double x) { return x * x; }

    private interface NearestVisitor {
        void visit(int vertex, int borderVertex, double distance);
    }

    /**
     * Dijkstra over the edges of the rest-of-head triangles from the {@code border} vertices: visits every vertex
     * reached (the border's own included, at distance 0) with its nearest border vertex.
     */
    private static void nearestBorder(Mesh mesh, boolean[] isFace, int[] border, double[] pos, NearestVisitor visitor) {
        int nv = mesh.vertexCount();
        int[] tris = mesh.triangles();
        int[] degree = new int[nv + 1];
        for (int t = 0; t < isFace.length; t++) {
            if (isFace[t]) continue;
            for (int c = 0; c < 3; c++) degree[tris[3 * t + c] + 1] += 2;
        }
        for (int v = 0; v < nv; v++) degree[v + 1] += degree[v];
        int[] adj = new int[degree[nv]], fill = degree.clone();
        for (int t = 0; t < isFace.length; t++) {
            if (isFace[t]) continue;
            for (int c = 0; c < 3; c++) {
                int p = tris[3 * t + c], q = tris[3 * t + (c + 1) % 3];
                adj[fill[p]++] = q;
                adj[fill[q]++] = p;
            }
        }
        double[] dist = new double[nv];
        int[] source = new int[nv];
        java.util.Arrays.fill(dist, Double.POSITIVE_INFINITY);
        boolean[] done = new boolean[nv];
        PriorityQueue<double[]> queue = new PriorityQueue<>((x, y) -> Double.compare(x[0], y[0]));
        for (int v : border) {
            dist[v] = 0;
            source[v] = v;
            queue.add(new double[] {0, v});
        }
        while (!queue.isEmpty()) {
            double[] top = queue.poll();
            int v = (int) top[1];
            if (done[v]) continue;
            done[v] = true;
            visitor.visit(v, source[v], dist[v]);
            for (int k = degree[v]; k < degree[v + 1]; k++) {
                int u = adj[k];
                double d = dist[v] + Math.sqrt(sq(pos[3 * u] - pos[3 * v]) + sq(pos[3 * u + 1] - pos[3 * v + 1])
                        + sq(pos[3 * u + 2] - pos[3 * v + 2]));
                if (d < dist[u]) {
                    dist[u] = d;
                    source[u] = source[v];
                    queue.add(new double[] {d, u});
                }
            }
        }
    }
}
