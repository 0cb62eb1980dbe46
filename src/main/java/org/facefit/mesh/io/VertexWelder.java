package org.facefit.mesh.io;

import java.util.HashMap;
import java.util.Map;

/**
 * Joins corners that sit at the same position into one vertex, for formats that store triangles as
 * loose corners (STL) or split vertices at every attribute seam (glTF), so that topology, boundary
 * loops and the mapping see one connected surface.
 *
 * <p>Tolerance: exact. Two corners are one vertex when their coordinates are equal as numbers
 * ({@code -0.0} equals {@code 0.0}); exporters write a shared vertex with the same bits each time,
 * and any tolerance would also join distinct vertices that happen to lie close together (closed
 * lips, eyelids). Vertices are numbered in the order their first corner is added.
 */
final class VertexWelder {
    private final Map<Key, Integer> index = new HashMap<>();
    private final DoubleArray positions;

    private record Key(double x, double y, double z) {
    }

    VertexWelder(int expectedVertices) {
        positions = new DoubleArray(Math.max(16, 3 * expectedVertices));
    }

    /** The vertex at (x, y, z): an existing one with exactly that position, or a new one. */
    int add(double x, double y, double z) {
        Key k = new Key(x + 0.0, y + 0.0, z + 0.0); // + 0.0 turns -0.0 into 0.0
        Integer i = index.get(k);
        if (i != null) return i;
        int n = positions.size() / 3;
        index.put(k, n);
        positions.add(x);
        positions.add(y);
        positions.add(z);
        return n;
    }

    int vertexCount() {
        return positions.size() / 3;
    }

    double[] positions() {
        return positions.toArray();
    }
}
