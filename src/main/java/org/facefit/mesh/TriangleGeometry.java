package org.facefit.mesh;

/**
 * Per-triangle geometry on flat #V by 3 positions and #F by 3 triangles: area, normal, corner
 * angles. Static helpers without allocation; vectors go into a caller's {@code dest} array.
 */
public final class TriangleGeometry {
    private TriangleGeometry() {
    }

    /**
     * Writes the cross product (p1 − p0) × (p2 − p0) of triangle t into dest[0..2]: its direction is
     * the normal (right-hand rule on the corner order), its length twice the area.
     */
    public static double[] crossProduct(double[] positions, int[] triangles, int t, double[] dest) {
        int a = 3 * triangles[3 * t], b = 3 * triangles[3 * t + 1], c = 3 * triangles[3 * t + 2];
        double ux = positions[b] - positions[a], uy = positions[b + 1] - positions[a + 1], uz = positions[b + 2] - positions[a + 2];
        double vx = positions[c] - positions[a], vy = positions[c + 1] - positions[a + 1], vz = positions[c + 2] - positions[a + 2];
        dest[0] = uy * vz - uz * vy;
        dest[1] = uz * vx - ux * vz;
        dest[2] = ux * vy - uy * vx;
        return dest;
    }

    /** The area of triangle t (half the length of the cross product). */
    public static double area(double[] positions, int[] triangles, int t) {
        double[] n = crossProduct(positions, triangles, t, new double[3]);
        return 0.5 * Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    }

    /** The unit normal of triangle t into dest; (0, 0, 0) for a zero-area triangle. */
    public static double[] normal(double[] positions, int[] triangles, int t, double[] dest) {
        crossProduct(positions, triangles, t, dest);
        double len = Math.sqrt(dest[0] * dest[0] + dest[1] * dest[1] + dest[2] * dest[2]);
        if (len > 0) { dest[0] /= len; dest[1] /= len; dest[2] /= len; }
        else { dest[0] = dest[1] = dest[2] = 0; }
        return dest;
    }

    /**
     * The interior angle (radians) at corner {@code corner} of triangle t, computed with atan2 of
     * |u × v| and u · v, which stays accurate for angles near 0 and π.
     */
    public static double angle(double[] positions, int[] triangles, int t, int corner) {
        int p = 3 * triangles[3 * t + corner];
        int q = 3 * triangles[3 * t + (corner + 1) % 3];
        int r = 3 * triangles[3 * t + (corner + 2) % 3];
        return angleAt(positions, p, q, r);
    }

    /** The angle at point p (flat offset) between the directions to q and r (flat offsets). */
    static double angleAt(double[] x, int p, int q, int r) {
        double ux = x[q] - x[p], uy = x[q + 1] - x[p + 1], uz = x[q + 2] - x[p + 2];
        double vx = x[r] - x[p], vy = x[r + 1] - x[p + 1], vz = x[r + 2] - x[p + 2];
        double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
        return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ux * vx + uy * vy + uz * vz);
    }

    /** The three corner angles of triangle t into dest[0..2]. */
    public static double[] angles(double[] positions, int[] triangles, int t, double[] dest) {
        for (int c = 0; c < 3; c++) dest[c] = angle(positions, triangles, t, c);
        return dest;
    }

    /** The total surface area of a mesh. */
    public static double totalArea(Mesh mesh) {
        double s = 0;
        for (int t = 0; t < mesh.triangleCount(); t++) s += area(mesh.positions(), mesh.triangles(), t);
        return s;
    }

    /**
     * The signed volume enclosed by the triangles (divergence theorem: sum of p0 · (p1 × p2) / 6).
     * Positive for a closed surface whose triangles are counter-clockwise seen from outside.
     *
     * @param which the triangles to sum over, or {@code null} for all
     */
    public static double signedVolume(double[] positions, int[] triangles, int[] which) {
        double s = 0;
        int n = which == null ? triangles.length / 3 : which.length;
        for (int i = 0; i < n; i++) s += tripleProduct(positions, triangles, which == null ? i : which[i]);
        return s / 6;
    }

    /** p0 · (p1 × p2) of triangle t: six times the signed volume of the tetrahedron (origin, t). */
    static double tripleProduct(double[] positions, int[] triangles, int t) {
        int a = 3 * triangles[3 * t], b = 3 * triangles[3 * t + 1], c = 3 * triangles[3 * t + 2];
        double cx = positions[b + 1] * positions[c + 2] - positions[b + 2] * positions[c + 1];
        double cy = positions[b + 2] * positions[c] - positions[b] * positions[c + 2];
        double cz = positions[b] * positions[c + 1] - positions[b + 1] * positions[c];
        return positions[a] * cx + positions[a + 1] * cy + positions[a + 2] * cz;
    }
}
