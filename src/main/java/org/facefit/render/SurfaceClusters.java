package org.facefit.render;

import java.util.Arrays;
import org.joml.FrustumIntersection;
import org.joml.Matrix4fc;
import org.joml.Vector4f;

/**
 * The indexed surface split into spatial clusters of at most {@link #TRIANGLES_PER_CLUSTER} triangles,
 * for culling on the CPU: a software rasteriser (llvmpipe) transforms and sets up every submitted
 * triangle on one thread, whatever GL_CULL_FACE later throws away, so triangles never submitted are
 * the saving. Pure arithmetic on the GL vertex positions of an {@link IndexedLayout}; no GL.
 *
 * <p>Build ({@link ClusterGrowth}): clusters grow as breadth-first patches over shared edges from seeds
 * taken along a Morton curve, adding neighbours whose normal stays close to the seed's (compact patches
 * with narrow normal cones). The reordered index buffer ({@link #indices}) is what is drawn; a cluster is a range of it.
 *
 * <p>Bounds ({@link #refresh}): per cluster a bounding sphere and a normal cone (unit axis and the cosine
 * of the largest angle between a triangle normal and the axis). Only clusters with a vertex whose
 * position changed since the last refresh are recomputed (a drag moves part of the head).
 *
 * <p>Culling ({@link #cull}), exact — a cluster is skipped only when none of its pixels could show:
 * <ul>
 * <li>outside the view frustum (its sphere outside one of the six planes);
 * <li>entirely back-facing: the eye lies behind every triangle's plane, bounded over the sphere and the
 *     cone — for d = eye − centre, a the axis, α the cone angle, r the radius: every triangle's
 *     {@code dot(n, eye − p) ≤ |d|·cos(∠(a, d) − α) + r < 0}. The head is an open mesh (neck, eyes), and
 *     back faces show through its holes: closing each boundary loop with a fan from its centroid gives a
 *     closed surface, whose first hit along a ray from an outside eye faces the eye, so a back face can
 *     show only where a cap lies in front of it, i.e. inside the screen box of its loop. A back-facing
 *     cluster is therefore culled only when its screen box misses every loop's box, and never while the
 *     eye is inside the mesh's bounding box.
 * </ul>
 */
final class SurfaceClusters {
    /** Largest cluster: small enough to cull finely, large enough that the draw ranges stay few. */
    static final int TRIANGLES_PER_CLUSTER = 256;
    /** Relative slack (of the eye distance) in the back-facing test, against float rounding. */
    static final float BACK_FACE_SLACK = 1e-4f;
    /**
     * A cluster grows over neighbours whose normal is within 20° of its seed's (cos 20° ≈ 0.94): narrow
     * cones make more clusters count as back-facing (35° culled half as many triangles on the 51k head,
     * seen from the front), at the price of more, smaller clusters (1,249 on the 51k head, 764 on the 3k one).
     */
    static final float GROW_ANGLE_COS = 0.94f;

    /** #F·3 GL vertex indices, cluster by cluster. */
    final int[] indices;
    /** Cluster c is triangles {@code first[c] .. first[c + 1] - 1} of {@link #indices}. */
    final int[] first;
    private final int vertexCount;
    /** Vertex → clusters using it (CSR). */
    private final int[] vcStart, vcList;
    /** Boundary loops (GL vertex indices), from the mesh's open edges. */
    private final int[][] loops;
    /** Per cluster: centre x, y, z, radius. */
    final float[] spheres;
    /** Per cluster: unit axis x, y, z, cosine of the cone's half-angle (−1: no cone, never back-facing). */
    final float[] cones;
    private final boolean[] dirty;
    private float[] lastPositions;
    private float minX, minY, minZ, maxX, maxY, maxZ;
    private int visibleTriangles;
    /** Scratch of {@link #normal}. */
    private final double[] n = new double[3];
    /** Culling's scratch: per visible cluster its distance bits and index, sorted nearest first. */
    private long[] order;

    /**
     * @param indices      GL triangles (3 per triangle) over the GL vertices
     * @param positions    GL vertices × 3, used for binning (the bounds follow later positions)
     * @param meshVertexOf per GL vertex its mesh vertex: vertices split at seams count as one for the
     *                     mesh's boundary (null: GL vertices are mesh vertices)
     */
    SurfaceClusters(int[] indices, float[] positions, int[] meshVertexOf) {
        int f = indices.length / 3;
        vertexCount = positions.length / 3;
        int[] cuts = new int[f + 1];
        int[] order = ClusterGrowth.grow(indices, positions, meshVertexOf, f, cuts);
        int n = cuts[f];
        this.indices = new int[indices.length];
        for (int k = 0; k < f; k++) System.arraycopy(indices, 3 * order[k], this.indices, 3 * k, 3);
        first = new int[n + 1];
        System.arraycopy(cuts, 0, first, 0, n);
        first[n] = f;
        spheres = new float[4 * n];
        cones = new float[4 * n];
        dirty = new boolean[n];
        Arrays.fill(dirty, true);
        // Vertex → clusters.
        int[] count = new int[vertexCount + 1];
        int[] seen = new int[vertexCount];
        Arrays.fill(seen, -1);
        for (int c = 0; c < n; c++) {
            for (int i = 3 * first[c]; i < 3 * first[c + 1]; i++) {
                int v = this.indices[i];
                if (seen[v] != c) { seen[v] = c; count[v + 1]++; }
            }
        }
        for (int v = 0; v < vertexCount; v++) count[v + 1] += count[v];
        vcStart = count.clone();
        vcList = new int[count[vertexCount]];
        int[] fill = Arrays.copyOf(count, vertexCount);
        Arrays.fill(seen, -1);
        for (int c = 0; c < n; c++) {
            for (int i = 3 * first[c]; i < 3 * first[c + 1]; i++) {
                int v = this.indices[i];
                if (seen[v] != c) { seen[v] = c; vcList[fill[v]++] = c; }
            }
        }
        loops = BoundaryLoops.of(indices, meshVertexOf, vertexCount);
    }

    int clusterCount() { return first.length - 1; }

    /** The positions of the last {@link #refresh} (kept copy; null before the first). */
    float[] positions() { return lastPositions; }

    /** Triangles drawn by the last {@link #cull}. */
    int visibleTriangles() { return visibleTriangles; }

    /** Boundary loops found (tests). */
    int loopCount() { return loops.length; }

    // ---------------------------------------------------------------- bounds

    /** Recomputes the bounds of every cluster with a vertex that moved since the last call (all, the first time). */
    void refresh(float[] positions) {
        if (positions.length != 3 * vertexCount) throw new IllegalArgumentException("positions of " + positions.length / 3
                + " vertices for clusters of " + vertexCount);
        if (lastPositions == null) {
            lastPositions = positions.clone();
        } else {
            for (int v = 0; v < vertexCount; v++) {
                int i = 3 * v;
                if (positions[i] != lastPositions[i] || positions[i + 1] != lastPositions[i + 1]
                        || positions[i + 2] != lastPositions[i + 2]) {
                    for (int k = vcStart[v]; k < vcStart[v + 1]; k++) dirty[vcList[k]] = true;
                    lastPositions[i] = positions[i];
                    lastPositions[i + 1] = positions[i + 1];
                    lastPositions[i + 2] = positions[i + 2];
                }
            }
        }
        boolean any = false;
        for (int c = 0; c < clusterCount(); c++) {
            if (!dirty[c]) continue;
            bounds(c, positions);
            dirty[c] = false;
            any = true;
        }
        if (any) {
            minX = minY = minZ = Float.MAX_VALUE;
            maxX = maxY = maxZ = -Float.MAX_VALUE;
            for (int c = 0; c < clusterCount(); c++) {
                float x = spheres[4 * c], y = spheres[4 * c + 1], z = spheres[4 * c + 2], r = spheres[4 * c + 3];
                minX = Math.min(minX, x - r); maxX = Math.max(maxX, x + r);
                minY = Math.min(minY, y - r); maxY = Math.max(maxY, y + r);
                minZ = Math.min(minZ, z - r); maxZ = Math.max(maxZ, z + r);
            }
        }
    }

    private void bounds(int c, float[] p) {
        float lx = Float.MAX_VALUE, ly = lx, lz = lx, hx = -lx, hy = -lx, hz = -lx;
        for (int i = 3 * first[c]; i < 3 * first[c + 1]; i++) {
            int v = 3 * indices[i];
            lx = Math.min(lx, p[v]); hx = Math.max(hx, p[v]);
            ly = Math.min(ly, p[v + 1]); hy = Math.max(hy, p[v + 1]);
            lz = Math.min(lz, p[v + 2]); hz = Math.max(hz, p[v + 2]);
        }
        float cx = (lx + hx) / 2, cy = (ly + hy) / 2, cz = (lz + hz) / 2;
        double r2 = 0;
        for (int i = 3 * first[c]; i < 3 * first[c + 1]; i++) {
            int v = 3 * indices[i];
            double dx = p[v] - cx, dy = p[v + 1] - cy, dz = p[v + 2] - cz;
            r2 = Math.max(r2, dx * dx + dy * dy + dz * dz);
        }
        spheres[4 * c] = cx;
        spheres[4 * c + 1] = cy;
        spheres[4 * c + 2] = cz;
        spheres[4 * c + 3] = (float) (Math.sqrt(r2) * (1 + 1e-5) + 1e-7);
        // Cone: axis = mean unit normal, angle = the widest normal from it.
        double sx = 0, sy = 0, sz = 0;
        boolean degenerate = false;
        for (int t = first[c]; t < first[c + 1] && !degenerate; t++) {
            if (!normal(p, t)) degenerate = true;
            else { sx += n[0]; sy += n[1]; sz += n[2]; }
        }
        double len = Math.sqrt(sx * sx + sy * sy + sz * sz);
        float cos = -1;
        if (!degenerate && len > 0) {
            sx /= len; sy /= len; sz /= len;
            double min = 1;
            for (int t = first[c]; t < first[c + 1]; t++) {
                normal(p, t);
                min = Math.min(min, n[0] * sx + n[1] * sy + n[2] * sz);
            }
            // Slightly wider than measured, for rounding; a cone of 90° or more is never back-facing.
            cos = min > 1e-3 ? (float) (min - 1e-5) : -1;
        }
        cones[4 * c] = (float) sx;
        cones[4 * c + 1] = (float) sy;
        cones[4 * c + 2] = (float) sz;
        cones[4 * c + 3] = cos;
    }

    /** Unit normal of triangle t (counter-clockwise = front) into {@link #n}; false if degenerate. */
    private boolean normal(float[] p, int t) {
        int a = 3 * indices[3 * t], b = 3 * indices[3 * t + 1], c = 3 * indices[3 * t + 2];
        double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (!(len > 1e-30)) return false;
        n[0] = nx / len;
        n[1] = ny / len;
        n[2] = nz / len;
        return true;
    }

    // ---------------------------------------------------------------- culling

    /**
     * The clusters to draw for a camera, as ranges of {@link #indices} in triangles: fills
     * {@code rangeFirst[k]}, {@code rangeCount[k]} (arrays of at least {@link #clusterCount()}) with
     * adjacent visible clusters merged, and returns the number of ranges. Needs a {@link #refresh} first.
     * Visible clusters come nearest first: with the plain shader llvmpipe tests depth before shading, so
     * surface hidden behind nearer clusters (the back of the head behind the face) is not shaded.
     */
    int cull(Matrix4fc viewProj, float eyeX, float eyeY, float eyeZ, int[] rangeFirst, int[] rangeCount) {
        if (lastPositions == null) throw new IllegalStateException("SurfaceClusters.refresh was never called");
        float[] positions = lastPositions;
        FrustumIntersection frustum = new FrustumIntersection(viewProj, true);
        boolean eyeOutside = eyeX < minX || eyeX > maxX || eyeY < minY || eyeY > maxY || eyeZ < minZ || eyeZ > maxZ;
        float[] loopBoxes = eyeOutside ? loopBoxes(viewProj, positions) : null;
        Vector4f q = new Vector4f();
        int ranges = 0;
        visibleTriangles = 0;
        int open = -1;
        if (order == null || order.length < clusterCount()) order = new long[clusterCount()];
        int visible = 0;
        for (int c = 0; c < clusterCount(); c++) {
            float x = spheres[4 * c], y = spheres[4 * c + 1], z = spheres[4 * c + 2], r = spheres[4 * c + 3];
            boolean draw = frustum.testSphere(x, y, z, r);
            if (draw && eyeOutside && backFacing(c, eyeX, eyeY, eyeZ)) {
                draw = overlapsLoop(viewProj, x, y, z, r, loopBoxes, q);
            }
            if (!draw) continue;
            // Nearest first (distance of the sphere's near side; non-negative floats sort as their bits).
            float d = (float) Math.max(0, Math.sqrt(sq(x - eyeX) + sq(y - eyeY) + sq(z - eyeZ)) - r);
            order[visible++] = (long) Float.floatToIntBits(d) << 32 | c;
        }
        Arrays.sort(order, 0, visible);
        for (int k = 0; k < visible; k++) {
            int c = (int) order[k];
            if (open >= 0 && rangeFirst[open] + rangeCount[open] == first[c]) {
                rangeCount[open] += first[c + 1] - first[c];
            } else {
                open = ranges++;
                rangeFirst[open] = first[c];
                rangeCount[open] = first[c + 1] - first[c];
            }
            visibleTriangles += first[c + 1] - first[c];
        }
        return ranges;
    }

    private static double sq(double v) { return v * v; }

    /** Whether the eye is behind the plane of every triangle of cluster c (sphere + cone bound). */
    boolean backFacing(int c, float ex, float ey, float ez) {
        float cos = cones[4 * c + 3];
        if (cos <= 0) return false;
        float dx = ex - spheres[4 * c], dy = ey - spheres[4 * c + 1], dz = ez - spheres[4 * c + 2];
        double dist2 = (double) dx * dx + (double) dy * dy + (double) dz * dz;
        double along = dx * cones[4 * c] + dy * cones[4 * c + 1] + dz * cones[4 * c + 2];
        double across = Math.sqrt(Math.max(0, dist2 - along * along));
        double sin = Math.sqrt(Math.max(0, 1 - (double) cos * cos));
        // max over the cone of dot(n, d) = |d| cos(∠(a, d) − α) = along·cos α + across·sin α.
        double bound = along * cos + across * sin + spheres[4 * c + 3] + BACK_FACE_SLACK * Math.sqrt(dist2);
        return bound < 0;
    }

    /** Per loop its NDC box (minX, minY, maxX, maxY); a loop reaching behind the eye covers everything. */
    private float[] loopBoxes(Matrix4fc m, float[] p) {
        float[] out = new float[4 * loops.length];
        Vector4f q = new Vector4f();
        for (int l = 0; l < loops.length; l++) {
            float lx = Float.MAX_VALUE, ly = lx, hx = -lx, hy = -lx;
            for (int v : loops[l]) {
                q.set(p[3 * v], p[3 * v + 1], p[3 * v + 2], 1).mul(m);
                if (q.w <= 0) { lx = ly = -Float.MAX_VALUE; hx = hy = Float.MAX_VALUE; break; }
                lx = Math.min(lx, q.x / q.w); hx = Math.max(hx, q.x / q.w);
                ly = Math.min(ly, q.y / q.w); hy = Math.max(hy, q.y / q.w);
            }
            out[4 * l] = lx; out[4 * l + 1] = ly; out[4 * l + 2] = hx; out[4 * l + 3] = hy;
        }
        return out;
    }

    /** Whether the screen box of the sphere's bounding cube meets any loop box (true when it reaches behind the eye). */
    private static boolean overlapsLoop(Matrix4fc m, float x, float y, float z, float r, float[] boxes, Vector4f q) {
        if (boxes.length == 0) return false;
        float lx = Float.MAX_VALUE, ly = lx, hx = -lx, hy = -lx;
        for (int k = 0; k < 8; k++) {
            q.set(x + ((k & 1) == 0 ? -r : r), y + ((k & 2) == 0 ? -r : r), z + ((k & 4) == 0 ? -r : r), 1).mul(m);
            if (q.w <= 0) return true;
            lx = Math.min(lx, q.x / q.w); hx = Math.max(hx, q.x / q.w);
            ly = Math.min(ly, q.y / q.w); hy = Math.max(hy, q.y / q.w);
        }
        for (int l = 0; l < boxes.length; l += 4) {
            if (lx <= boxes[l + 2] && hx >= boxes[l] && ly <= boxes[l + 3] && hy >= boxes[l + 1]) return true;
        }
        return false;
    }
}
