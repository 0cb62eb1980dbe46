package org.facefit.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Fixes what is safe to fix without guessing the intended surface, and says what it did:
 * <ol>
 *   <li>drops triangles that touch a NaN/Inf vertex, degenerate triangles (repeated index),
 *       zero-area triangles ({@link MeshValidation#DEFAULT_RELATIVE_AREA_TOLERANCE}) and duplicates
 *       (keeping the first);</li>
 *   <li>removes vertices no triangle uses, re-indexing positions, UVs, normals (unused entries of
 *       those are removed too), vertex colours, groups and source faces consistently;</li>
 *   <li>makes the orientation consistent in each component by a breadth-first walk that flips
 *       triangles to agree with their neighbours across two-triangle edges; then turns a closed
 *       component outward (positive signed volume), and otherwise keeps the orientation most of its
 *       triangles had.</li>
 * </ol>
 * Non-manifold edges and vertices are left alone (cutting them needs a decision about which
 * sheet is which); a non-orientable component (a Möbius strip) keeps the conflicts the walk cannot
 * resolve, and the result says so.
 */
public final class MeshRepair {
    /** A repaired mesh and what was done, one line per action (empty if nothing was needed). */
    public record Result(Mesh mesh, List<String> actions) {
        public Result {
            actions = List.copyOf(actions);
        }

        public boolean changed() { return !actions.isEmpty(); }
    }

    private MeshRepair() {
    }

    public static Result repair(Mesh mesh) {
        return repair(mesh, MeshValidation.DEFAULT_RELATIVE_AREA_TOLERANCE);
    }

    public static Result repair(Mesh mesh, double relativeAreaTolerance) {
        List<String> actions = new ArrayList<>();
        int nf = mesh.triangleCount();
        int[] tri = mesh.triangles();
        MeshTopology topo = MeshTopology.of(mesh);
        boolean[] nonFinite = MeshValidation.nonFiniteVertices(mesh.positions());
        boolean[] zero = MeshValidation.zeroAreaTriangles(mesh, topo, nonFinite, relativeAreaTolerance);
        boolean[] dupRaw = MeshValidation.duplicateTriangles(tri, topo);
        boolean[] keep = new boolean[nf];
        int nanDrop = 0, degDrop = 0, zeroDrop = 0, dupDrop = 0;
        for (int t = 0; t < nf; t++) {
            if (nonFinite[tri[3 * t]] || nonFinite[tri[3 * t + 1]] || nonFinite[tri[3 * t + 2]]) nanDrop++;
            else if (topo.isDegenerate(t)) degDrop++;
            else if (zero[t]) zeroDrop++;
            else if (dupRaw[t]) dupDrop++;
            else keep[t] = true;
        }
        note(actions, nanDrop, "triangle touching a NaN/Inf vertex", "triangles touching NaN/Inf vertices");
        note(actions, degDrop, "degenerate triangle (repeated vertex index)", "degenerate triangles (repeated vertex index)");
        note(actions, zeroDrop, "zero-area triangle", "zero-area triangles");
        note(actions, dupDrop, "duplicate triangle", "duplicate triangles");
        Mesh kept = compact(mesh, keep, actions);
        orient(kept, actions);
        return new Result(kept, actions);
    }

    private static void note(List<String> actions, int n, String one, String many) {
        if (n > 0) actions.add("dropped " + n + " " + (n == 1 ? one : many));
    }

    /** A new mesh with the kept triangles and only the vertices, UVs and normals they use. */
    static Mesh compact(Mesh mesh, boolean[] keep, List<String> actions) {
        int nf = mesh.triangleCount(), nv = mesh.vertexCount();
        int[] tri = mesh.triangles();
        int kf = 0;
        for (boolean k : keep) if (k) kf++;
        int[] vmap = new int[nv];
        Arrays.fill(vmap, -1);
        int kv = 0;
        for (int t = 0; t < nf; t++) {
            if (!keep[t]) continue;
            for (int c = 0; c < 3; c++) if (vmap[tri[3 * t + c]] < 0) vmap[tri[3 * t + c]] = kv++;
        }
        // Keep the original vertex order (renumber ascending) so ids stay recognizable.
        kv = 0;
        boolean[] used = new boolean[nv];
        for (int v = 0; v < nv; v++) used[v] = vmap[v] >= 0;
        for (int v = 0; v < nv; v++) vmap[v] = used[v] ? kv++ : -1;
        if (kv < nv) actions.add("removed " + (nv - kv) + (nv - kv == 1 ? " unreferenced vertex" : " unreferenced vertices"));
        if (kf == nf && kv == nv) return mesh.copy();

        double[] x = mesh.positions();
        double[] nx = new double[3 * kv];
        for (int v = 0; v < nv; v++) if (vmap[v] >= 0) System.arraycopy(x, 3 * v, nx, 3 * vmap[v], 3);
        int[] ntri = new int[3 * kf], ngroup = new int[kf], nsrc = new int[kf];
        int[] keptIds = new int[kf];
        int j = 0;
        for (int t = 0; t < nf; t++) {
            if (!keep[t]) continue;
            keptIds[j] = t;
            for (int c = 0; c < 3; c++) ntri[3 * j + c] = vmap[tri[3 * t + c]];
            ngroup[j] = mesh.triangleGroups()[t];
            nsrc[j] = mesh.triangleSourceFaces()[t];
            j++;
        }
        Mesh.Builder b = Mesh.builder(nx, ntri).triangleGroups(ngroup, mesh.groups()).triangleSourceFaces(nsrc).materials(mesh.materials());
        if (mesh.hasVertexColors()) {
            double[] rgb = mesh.vertexColors(), nrgb = new double[3 * kv];
            for (int v = 0; v < nv; v++) if (vmap[v] >= 0) System.arraycopy(rgb, 3 * v, nrgb, 3 * vmap[v], 3);
            b.vertexColors(nrgb);
        }
        if (mesh.hasTexCoords()) {
            int[][] r = compactCorners(mesh.texCoords(), 2, mesh.triangleTexCoords(), keptIds);
            b.texCoords(gather(mesh.texCoords(), 2, r[1]), r[0]);
        }
        if (mesh.hasNormals()) {
            int[][] r = compactCorners(mesh.normals(), 3, mesh.triangleNormals(), keptIds);
            b.normals(gather(mesh.normals(), 3, r[1]), r[0]);
        }
        return b.build();
    }

    /** Returns {new corner indices, old index of each new entry}. */
    private static int[][] compactCorners(double[] values, int dim, int[] corners, int[] keptIds) {
        int n = values.length / dim;
        int[] map = new int[n];
        Arrays.fill(map, -1);
        boolean[] used = new boolean[n];
        for (int t : keptIds) for (int c = 0; c < 3; c++) used[corners[3 * t + c]] = true;
        int k = 0;
        int[] old = new int[n];
        for (int i = 0; i < n; i++) if (used[i]) { old[k] = i; map[i] = k++; }
        int[] nc = new int[3 * keptIds.length];
        for (int j = 0; j < keptIds.length; j++) for (int c = 0; c < 3; c++) nc[3 * j + c] = map[corners[3 * keptIds[j] + c]];
        return new int[][] {nc, Arrays.copyOf(old, k)};
    }

    private static double[] gather(double[] values, int dim, int[] old) {
        double[] out = new double[old.length * dim];
        for (int i = 0; i < old.length; i++) System.arraycopy(values, dim * old[i], out, dim * i, dim);
        return out;
    }

    /**
     * Makes orientation consistent per component, in place on {@code mesh}'s corner arrays (a
     * triangle is flipped by swapping its corners 1 and 2, in positions, UV and normal corners alike).
     */
    static void orient(Mesh mesh, List<String> actions) {
        int[] tri = mesh.triangles();
        int nf = mesh.triangleCount();
        MeshTopology topo = MeshTopology.of(mesh);
        ConnectedComponents cc = ConnectedComponents.ofTriangles(topo);
        boolean[] flip = new boolean[nf], seen = new boolean[nf];
        int[] queue = new int[nf];
        int totalFlipped = 0, conflicts = 0, outward = 0, nonOrientable = 0;
        int[] members = new int[nf];
        for (int s = 0; s < nf; s++) {
            if (seen[s] || topo.isDegenerate(s)) continue;
            int head = 0, tail = 0, m = 0, compConflicts = 0;
            boolean closed = true;
            queue[tail++] = s;
            seen[s] = true;
            while (head < tail) {
                int t = queue[head++];
                members[m++] = t;
                for (int i = 0; i < 3; i++) {
                    int c = 3 * t + i;
                    int e = topo.triangleEdge(t, i);
                    if (topo.edgeTriangleCount(e) != 2) { closed = false; continue; }
                    int o = topo.twin(c);
                    int u = o / 3;
                    // Same direction along the shared edge means one of the two must be flipped.
                    boolean sameDirection = tri[c] == tri[o];
                    boolean wantFlip = flip[t] ^ sameDirection;
                    if (!seen[u]) {
                        seen[u] = true;
                        flip[u] = wantFlip;
                        queue[tail++] = u;
                    } else if (flip[u] != wantFlip && u > t) {
                        compConflicts++; // each edge is seen from both sides: count it once
                    }
                }
            }
            int[] comp = Arrays.copyOf(members, m);
            int flipped = 0;
            for (int t : comp) if (flip[t]) flipped++;
            if (compConflicts > 0) {
                nonOrientable++;
                conflicts += compConflicts;
                closed = false;
            }
            boolean reverseAll;
            if (closed) {
                double vol = signedVolumeWithFlips(mesh.positions(), tri, comp, flip);
                reverseAll = vol < 0;
                if (reverseAll) outward++;
            } else {
                reverseAll = flipped * 2 > m;
            }
            if (reverseAll) {
                for (int t : comp) flip[t] = !flip[t];
                flipped = m - flipped;
            }
            totalFlipped += flipped;
        }
        if (totalFlipped > 0) {
            int[] uv = mesh.triangleTexCoords(), nn = mesh.triangleNormals();
            for (int t = 0; t < nf; t++) {
                if (!flip[t]) continue;
                swap(tri, 3 * t + 1, 3 * t + 2);
                if (uv != null) swap(uv, 3 * t + 1, 3 * t + 2);
                if (nn != null) swap(nn, 3 * t + 1, 3 * t + 2);
            }
            actions.add("flipped " + totalFlipped + (totalFlipped == 1 ? " triangle" : " triangles")
                    + " to make the orientation consistent" + (outward > 0 ? " (" + outward + " closed component"
                    + (outward == 1 ? "" : "s") + " turned outward)" : "") + " in " + cc.count()
                    + (cc.count() == 1 ? " component" : " components"));
        }
        if (nonOrientable > 0) {
            actions.add("could not orient " + nonOrientable + (nonOrientable == 1 ? " component" : " components")
                    + " consistently (non-orientable, like a Möbius strip): " + conflicts + " edge"
                    + (conflicts == 1 ? "" : "s") + " left inconsistent");
        }
    }

    private static double signedVolumeWithFlips(double[] x, int[] tri, int[] comp, boolean[] flip) {
        double s = 0;
        for (int t : comp) {
            double v = TriangleGeometry.tripleProduct(x, tri, t);
            s += flip[t] ? -v : v;
        }
        return s;
    }

    private static void swap(int[] a, int i, int j) {
        int x = a[i];
        a[i] = a[j];
        a[j] = x;
    }
}
