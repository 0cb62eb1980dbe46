package org.facefit.mesh.io;

/**
 * Joins corners that sit at the same position into one vertex, for formats that store triangles as
 * loose corners (STL) or split vertices at every attribute seam (glTF), so that topology, boundary
 * loops and the mapping see one connected surface.
 *
 * <p>Tolerance: exact. Two corners are one vertex when their coordinates are equal as numbers
 * ({@code -0.0} equals {@code 0.0}); exporters write a shared vertex with the same bits each time,
 * and any tolerance would also join distinct vertices that happen to lie close together (closed
 * lips, eyelids). Vertices are numbered in the order their first corner is added.
 *
 * <p>An open-addressing hash table of vertex numbers (no object per corner), kept at most half full.
 */
final class VertexWelder {
    private final DoubleArray positions;
    private int[] table; // vertex number + 1, 0 = empty
    private int count;

    VertexWelder(int expectedVertices) {
        positions = new DoubleArray(Math.max(16, 3 * expectedVertices));
        table = new int[Integer.highestOneBit(Math.max(16, 2 * expectedVertices)) << 1];
    }

    private static int hash(double x, double y, double z) {
        long h = Double.doubleToLongBits(x) * 0x9E3779B97F4A7C15L;
        h = (h ^ Double.doubleToLongBits(y)) * 0xC2B2AE3D27D4EB4FL;
        h = (h ^ Double.doubleToLongBits(z)) * 0x165667B19E3779F9L;
        return (int) (h ^ (h >>> 32));
    }

    /** The vertex at (x, y, z): an existing one with exactly that position, or a new one. */
    int add(double x, double y, double z) {
        x += 0.0; // turns -0.0 into 0.0
        y += 0.0;
        z += 0.0;
        int mask = table.length - 1;
        double[] p = positions.raw();
        for (int i = hash(x, y, z) & mask; ; i = (i + 1) & mask) {
            int v = table[i] - 1;
            if (v < 0) {
                table[i] = count + 1;
                positions.add(x);
                positions.add(y);
                positions.add(z);
                if (++count > table.length / 2) rehash();
                return count - 1;
            }
            if (p[3 * v] == x && p[3 * v + 1] == y && p[3 * v + 2] == z) return v;
        }
    }

    private void rehash() {
        int[] t = new int[table.length * 2];
        int mask = t.length - 1;
        double[] p = positions.raw();
        for (int v = 0; v < count; v++) {
            int i = hash(p[3 * v], p[3 * v + 1], p[3 * v + 2]) & mask;
            while (t[i] != 0) i = (i + 1) & mask;
            t[i] = v + 1;
        }
        table = t;
    }

    int vertexCount() {
        return count;
    }

    double[] positions() {
        return positions.toArray();
    }
}
