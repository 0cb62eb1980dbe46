package org.facefit.render;

import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;

/**
 * A coarser triangle list over the <em>same</em> GL vertices, for interactive frames of dense meshes
 * (an interactive level of detail; never drawn at rest): vertex clustering on a uniform grid (Rossignac
 * and Borrel 1993). Each occupied grid cell keeps one of its own vertices — the one nearest the cell's
 * mean — and a triangle survives, re-pointed at the kept vertices, when its three corners fall in three
 * different cells. Because the kept vertices are vertices of the full mesh, the coarse surface follows a
 * drag through the same vertex buffers (positions, normals and UVs uploaded once for both); only the
 * index list differs. Vertices on the mesh's open boundary keep cells of their own, so openings keep their
 * outline. Pure arithmetic, no GL; built once per layout from the positions at that time.
 */
final class InteractiveLod {
    private InteractiveLod() {
    }

    /**
     * @param indices         GL triangles (3 per triangle) over the GL vertices
     * @param positions       GL vertices × 3
     * @param targetTriangles about how many triangles the result should have
     * @return the coarse triangles (3 indices each, into the same GL vertices), winding kept
     */
    static int[] decimate(int[] indices, float[] positions, int targetTriangles) {
        return decimate(indices, positions, targetTriangles, null);
    }

    /**
     * As {@link #decimate(int[], float[], int)}, with the GL vertices where {@code exact} is true each in
     * a cell of its own: every edge between two of them survives. The renderer passes the mesh's open
     * boundary (the lips' inner edge, the eyes, the neck), so that an opening keeps its exact outline —
     * with shared cells a mouth opening during a drag showed gaps along the inner lips.
     */
    static int[] decimate(int[] indices, float[] positions, int targetTriangles, boolean[] exact) {
        int f = indices.length / 3, n = positions.length / 3;
        if (targetTriangles >= f || n == 0) return indices.clone();
        double area = 0;
        for (int t = 0; t < f; t++) area += area(indices, positions, t);
        // A closed-ish surface has about twice as many triangles as vertices: aim at target/2 cells.
        double cell = Math.sqrt(area / Math.max(1, targetTriangles / 2.0));
        float lx = Float.MAX_VALUE, ly = lx, lz = lx;
        for (int v = 0; v < n; v++) {
            lx = Math.min(lx, positions[3 * v]);
            ly = Math.min(ly, positions[3 * v + 1]);
            lz = Math.min(lz, positions[3 * v + 2]);
        }
        // Cell of each vertex, and each cell's mean.
        Map<Long, Integer> cellIds = new HashMap<>();
        int[] cellOf = new int[n];
        for (int v = 0; v < n; v++) {
            long kx = (long) ((positions[3 * v] - lx) / cell), ky = (long) ((positions[3 * v + 1] - ly) / cell),
                    kz = (long) ((positions[3 * v + 2] - lz) / cell);
            // grid keys are below 2^63 (21 bits an axis); an exact vertex gets a key of its own above them
            long key = exact != null && exact[v] ? -1L - v : kx << 42 | ky << 21 | kz;
            Integer id = cellIds.get(key);
            if (id == null) {
                id = cellIds.size();
                cellIds.put(key, id);
            }
            cellOf[v] = id;
        }
        int cells = cellIds.size();
        double[] mean = new double[3 * cells];
        int[] count = new int[cells];
        for (int v = 0; v < n; v++) {
            int c = cellOf[v];
            mean[3 * c] += positions[3 * v];
            mean[3 * c + 1] += positions[3 * v + 1];
            mean[3 * c + 2] += positions[3 * v + 2];
            count[c]++;
        }
        int[] keep = new int[cells];
        double[] best = new double[cells];
        Arrays.fill(keep, -1);
        for (int v = 0; v < n; v++) {
            int c = cellOf[v];
            double dx = positions[3 * v] - mean[3 * c] / count[c], dy = positions[3 * v + 1] - mean[3 * c + 1] / count[c],
                    dz = positions[3 * v + 2] - mean[3 * c + 2] / count[c];
            double d = dx * dx + dy * dy + dz * dz;
            if (keep[c] < 0 || d < best[c]) {
                keep[c] = v;
                best[c] = d;
            }
        }
        int[] out = new int[indices.length];
        int m = 0;
        Set<Long> seen = new HashSet<>();
        for (int t = 0; t < f; t++) {
            int a = cellOf[indices[3 * t]], b = cellOf[indices[3 * t + 1]], c = cellOf[indices[3 * t + 2]];
            if (a == b || b == c || a == c) continue;
            // One triangle per cell triple and orientation (two opposite ones may both show: a thin part).
            int lo = Math.min(a, Math.min(b, c));
            int r = lo == a ? 0 : (lo == b ? 1 : 2);
            int[] tri = {a, b, c};
            long key = ((long) tri[r] * cells + tri[(r + 1) % 3]) * cells + tri[(r + 2) % 3];
            if (!seen.add(key)) continue;
            out[m++] = keep[a];
            out[m++] = keep[b];
            out[m++] = keep[c];
        }
        return Arrays.copyOf(out, m);
    }

    /** Per GL vertex of {@code l}: whether its mesh vertex lies on the mesh's open boundary (all copies along a UV seam). */
    static boolean[] boundaryVertices(IndexedLayout l) {
        int n = l.vertexCount();
        int meshVertices = 0;
        for (int v : l.vertexOf) meshVertices = Math.max(meshVertices, v + 1);
        boolean[] onLoop = new boolean[meshVertices];
        for (int[] loop : BoundaryLoops.of(l.indices, l.vertexOf, n)) for (int g : loop) onLoop[l.vertexOf[g]] = true;
        boolean[] out = new boolean[n];
        for (int g = 0; g < n; g++) out[g] = onLoop[l.vertexOf[g]];
        return out;
    }

    private static double area(int[] ix, float[] p, int t) {
        int a = 3 * ix[3 * t], b = 3 * ix[3 * t + 1], c = 3 * ix[3 * t + 2];
        double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        return 0.5 * Math.sqrt(nx * nx + ny * ny + nz * nz);
    }
}
