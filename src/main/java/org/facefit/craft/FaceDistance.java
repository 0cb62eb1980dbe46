package org.facefit.craft;

import java.util.TreeSet;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.ReferenceModel;

/** Mean vertex distance between two faces in the same topology: how close crafting came to a target. */
public final class FaceDistance {
    private FaceDistance() {
    }

    /** Mean over every vertex, mesh units. */
    public static double mean(double[] a, double[] b) {
        return mean(a, b, java.util.stream.IntStream.range(0, a.length / 3).toArray());
    }

    /** Mean over {@code vertices}, mesh units. */
    public static double mean(double[] a, double[] b, int[] vertices) {
        if (a.length != b.length) throw new IllegalArgumentException("faces of " + a.length / 3 + " and " + b.length / 3 + " vertices");
        double s = 0;
        for (int v : vertices) {
            double dx = a[3 * v] - b[3 * v], dy = a[3 * v + 1] - b[3 * v + 1], dz = a[3 * v + 2] - b[3 * v + 2];
            s += Math.sqrt(dx * dx + dy * dy + dz * dz);
        }
        return vertices.length == 0 ? 0 : s / vertices.length;
    }

    /** The union of the face regions, ascending. */
    public static int[] faceVertices(ReferenceModel ref) {
        TreeSet<Integer> s = new TreeSet<>();
        for (FaceRegion r : FaceRegion.values()) for (int v : ref.region(r)) s.add(v);
        return s.stream().mapToInt(Integer::intValue).toArray();
    }
}
