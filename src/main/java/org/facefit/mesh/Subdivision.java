package org.facefit.mesh;

import java.util.function.IntUnaryOperator;

/**
 * Subdivision by 4-to-1 triangle splits: every edge gets a new vertex, every triangle four children.
 *
 * <ul>
 *   <li>{@link #loop(Mesh, int)}: Loop (1987, "Smooth subdivision surfaces based on triangles"). New
 *       edge vertex 3/8 (a + b) + 1/8 (c + d) inside, (a + b)/2 on a boundary edge; old vertex of
 *       valence n moves to (1 − nβ) v + β Σ neighbours with β = (5/8 − (3/8 + ¼ cos 2π/n)²)/n, and a
 *       boundary vertex to ¾ v + ⅛ (its two boundary neighbours), so boundary curves subdivide as
 *       cubic B-splines independently of the interior. Vertices where edges of other than two triangles
 *       meet other than twice (corners of non-manifold sheets) stay fixed.</li>
 *   <li>{@link #midpoint(Mesh, int)}: positions linear (edge midpoints, old vertices unchanged), so the
 *       surface does not change — a finer sampling of the same triangles.</li>
 * </ul>
 *
 * <p>Both keep per-corner texture coordinates, interpolated linearly on the UV side: a new UV is the
 * midpoint of the UV pair at the edge's two corners, shared by the triangles that share that UV pair,
 * so a seam (two UV pairs on one edge) stays a seam. Groups, materials and source faces pass to the
 * children; vertex colours are interpolated linearly (edge vertex = mean of the edge's ends); normals
 * are dropped (recompute them, e.g. {@link VertexNormals}).
 *
 * <p>Counts per level: V' = V + E, F' = 4F, E' = 2E + 3F, so V − E + F (Euler) is preserved. Vertex
 * ids 0…V−1 keep their meaning; vertex V + e is the new vertex on edge e of {@link MeshTopology}.
 * Triangle t's children are 4t … 4t + 3 (the corner children at corners 0, 1, 2, then the middle one).
 */
public final class Subdivision {
    private Subdivision() {
    }

    /** Loop subdivision, {@code levels} times (0 gives a copy). */
    public static Mesh loop(Mesh mesh, int levels) {
        return repeat(mesh, levels, true);
    }

    /** Midpoint (linear) 4-1 subdivision, {@code levels} times (0 gives a copy). */
    public static Mesh midpoint(Mesh mesh, int levels) {
        return repeat(mesh, levels, false);
    }

    private static Mesh repeat(Mesh mesh, int levels, boolean smooth) {
        if (levels < 0) throw new IllegalArgumentException("levels must be >= 0, got " + levels);
        if (levels > 0 && (long) mesh.triangleCount() << (2 * levels) > Integer.MAX_VALUE / 3) {
            throw new IllegalArgumentException(levels + " levels would make more than " + Integer.MAX_VALUE / 3 + " triangles");
        }
        Mesh m = mesh;
        for (int i = 0; i < levels; i++) m = step(m, smooth);
        return levels == 0 ? mesh.copy() : m;
    }

    /** Loop's valence weight β(n). */
    static double loopBeta(int n) {
        double c = 0.375 + 0.25 * Math.cos(2 * Math.PI / n);
        return (0.625 - c * c) / n;
    }

    private static Mesh step(Mesh mesh, boolean smooth) {
        MeshTopology topo = MeshTopology.of(mesh);
        int nv = mesh.vertexCount(), nf = mesh.triangleCount(), ne = topo.edgeCount();
        for (int t = 0; t < nf; t++) {
            if (topo.isDegenerate(t)) throw new IllegalArgumentException("triangle " + t
                    + " repeats a vertex; repair the mesh before subdividing");
        }
        double[] x = mesh.positions();
        int[] tri = mesh.triangles();
        double[] nx = new double[3 * (nv + ne)];

        // Old (even) vertices.
        if (!smooth) {
            System.arraycopy(x, 0, nx, 0, 3 * nv);
        } else {
            for (int v = 0; v < nv; v++) {
                int n = topo.degree(v), creases = 0, b0 = -1, b1 = -1;
                for (int k = 0; k < n; k++) {
                    if (topo.edgeTriangleCount(topo.neighborEdge(v, k)) != 2) {
                        if (creases == 0) b0 = topo.neighbor(v, k); else b1 = topo.neighbor(v, k);
                        creases++;
                    }
                }
                int o = 3 * v;
                if (n > 0 && creases == 0) {
                    double beta = loopBeta(n), w = 1 - n * beta;
                    double sx = 0, sy = 0, sz = 0;
                    for (int k = 0; k < n; k++) {
                        int u = 3 * topo.neighbor(v, k);
                        sx += x[u]; sy += x[u + 1]; sz += x[u + 2];
                    }
                    nx[o] = w * x[o] + beta * sx;
                    nx[o + 1] = w * x[o + 1] + beta * sy;
                    nx[o + 2] = w * x[o + 2] + beta * sz;
                } else if (creases == 2) {
                    int p = 3 * b0, q = 3 * b1;
                    nx[o] = 0.75 * x[o] + 0.125 * (x[p] + x[q]);
                    nx[o + 1] = 0.75 * x[o + 1] + 0.125 * (x[p + 1] + x[q + 1]);
                    nx[o + 2] = 0.75 * x[o + 2] + 0.125 * (x[p + 2] + x[q + 2]);
                } else {
                    nx[o] = x[o]; nx[o + 1] = x[o + 1]; nx[o + 2] = x[o + 2];
                }
            }
        }
        // New (odd) vertices, one per edge.
        for (int e = 0; e < ne; e++) {
            int a = 3 * topo.edgeA(e), b = 3 * topo.edgeB(e), o = 3 * (nv + e);
            if (smooth && topo.edgeTriangleCount(e) == 2) {
                int c = 3 * tri[MeshTopology.prevCorner(topo.edgeCorner(e, 0))];
                int d = 3 * tri[MeshTopology.prevCorner(topo.edgeCorner(e, 1))];
                for (int k = 0; k < 3; k++) nx[o + k] = 0.375 * (x[a + k] + x[b + k]) + 0.125 * (x[c + k] + x[d + k]);
            } else {
                for (int k = 0; k < 3; k++) nx[o + k] = 0.5 * (x[a + k] + x[b + k]);
            }
        }

        int[] ntri = new int[12 * nf];
        splitCorners(tri, nf, i -> nv + topo.triangleEdge(i / 3, i % 3), ntri);

        int[] groups = mesh.triangleGroups(), src = mesh.triangleSourceFaces();
        int[] ng = new int[4 * nf], ns = new int[4 * nf];
        for (int t = 0; t < nf; t++) {
            for (int k = 0; k < 4; k++) {
                ng[4 * t + k] = groups[t];
                ns[4 * t + k] = src[t];
            }
        }
        Mesh.Builder out = Mesh.builder(nx, ntri).triangleGroups(ng, mesh.groups()).triangleSourceFaces(ns).materials(mesh.materials());
        if (mesh.hasVertexColors()) {
            // Colours are attributes, not geometry: linear for both schemes (edge vertex = mean of its ends).
            double[] rgb = mesh.vertexColors(), nrgb = new double[3 * (nv + ne)];
            System.arraycopy(rgb, 0, nrgb, 0, 3 * nv);
            for (int e = 0; e < ne; e++) {
                int a = 3 * topo.edgeA(e), b = 3 * topo.edgeB(e), o = 3 * (nv + e);
                for (int k = 0; k < 3; k++) nrgb[o + k] = 0.5 * (rgb[a + k] + rgb[b + k]);
            }
            out.vertexColors(nrgb);
        }
        if (mesh.hasTexCoords()) {
            double[] uv = mesh.texCoords();
            int[] tuv = mesh.triangleTexCoords();
            int nt = uv.length / 2;
            LongIntHashMap mids = new LongIntHashMap(3 * nf / 2 + 16);
            int[] midOf = new int[3 * nf];
            int count = nt;
            for (int c = 0; c < 3 * nf; c++) {
                int p = tuv[c], q = tuv[MeshTopology.nextCorner(c)];
                long key = ((long) Math.min(p, q) << 32) | Math.max(p, q);
                int id = mids.putIfAbsent(key, count);
                if (id == LongIntHashMap.MISSING) id = count++;
                midOf[c] = id;
            }
            double[] nuv = new double[2 * count];
            System.arraycopy(uv, 0, nuv, 0, 2 * nt);
            for (int c = 0; c < 3 * nf; c++) {
                int id = midOf[c], p = 2 * tuv[c], q = 2 * tuv[MeshTopology.nextCorner(c)];
                nuv[2 * id] = 0.5 * (uv[p] + uv[q]);
                nuv[2 * id + 1] = 0.5 * (uv[p + 1] + uv[q + 1]);
            }
            int[] ntuv = new int[12 * nf];
            splitCorners(tuv, nf, i -> midOf[i], ntuv);
            out.texCoords(nuv, ntuv);
        }
        return out.build();
    }

    /**
     * Writes the four children of every triangle: corners {@code v} from {@code corners}, edge points
     * from {@code mid} (indexed by the corner that starts the edge).
     */
    private static void splitCorners(int[] corners, int nf, IntUnaryOperator mid, int[] out) {
        for (int t = 0; t < nf; t++) {
            int v0 = corners[3 * t], v1 = corners[3 * t + 1], v2 = corners[3 * t + 2];
            int m0 = mid.applyAsInt(3 * t), m1 = mid.applyAsInt(3 * t + 1), m2 = mid.applyAsInt(3 * t + 2);
            int o = 12 * t;
            out[o] = v0; out[o + 1] = m0; out[o + 2] = m2;
            out[o + 3] = m0; out[o + 4] = v1; out[o + 5] = m1;
            out[o + 6] = m2; out[o + 7] = m1; out[o + 8] = v2;
            out[o + 9] = m0; out[o + 10] = m1; out[o + 11] = m2;
        }
    }
}
