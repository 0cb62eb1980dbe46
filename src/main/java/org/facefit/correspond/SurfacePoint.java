package org.facefit.correspond;

import org.facefit.mesh.Mesh;

/**
 * A point on a triangle mesh: either a vertex, or a point inside a triangle given by barycentric
 * coordinates (b0, b1, b2) of its corners 0, 1, 2 (they sum to 1).
 *
 * <p>Vertex points have {@code vertex >= 0} and {@code triangle == -1}; triangle points have
 * {@code vertex == -1}. A surface point refers to the mesh by ids only, so it moves with the
 * surface when a deformation moves the vertices.
 */
public record SurfacePoint(int vertex, int triangle, double b0, double b1, double b2) {
    /** How far from 1 the barycentric coordinates may sum. */
    public static final double BARYCENTRIC_SUM_TOLERANCE = 1e-6;

    public SurfacePoint {
        if (vertex >= 0) {
            if (triangle != -1) throw new IllegalArgumentException("a vertex point has no triangle");
        } else {
            if (vertex != -1) throw new IllegalArgumentException("vertex id " + vertex);
            if (triangle < 0) throw new IllegalArgumentException("a surface point needs a vertex or a triangle");
            if (!Double.isFinite(b0) || !Double.isFinite(b1) || !Double.isFinite(b2)) {
                throw new IllegalArgumentException("barycentric coordinates must be finite");
            }
            if (Math.abs(b0 + b1 + b2 - 1) > BARYCENTRIC_SUM_TOLERANCE) {
                throw new IllegalArgumentException("barycentric coordinates sum to " + (b0 + b1 + b2) + ", not 1");
            }
        }
    }

    /** The point at vertex v. */
    public static SurfacePoint ofVertex(int v) {
        if (v < 0) throw new IllegalArgumentException("vertex id " + v);
        return new SurfacePoint(v, -1, 1, 0, 0);
    }

    /** The point with barycentric coordinates (b0, b1, b2) in triangle t. */
    public static SurfacePoint onTriangle(int t, double b0, double b1, double b2) {
        return new SurfacePoint(-1, t, b0, b1, b2);
    }

    public boolean isVertex() { return vertex >= 0; }

    /** Whether the ids are in range for the mesh. */
    public boolean isValidFor(Mesh mesh) {
        return isVertex() ? vertex < mesh.vertexCount() : triangle < mesh.triangleCount();
    }

    /** The 3D position on the mesh's current positions; writes into dest (length 3) and returns it. */
    public double[] position(Mesh mesh, double[] dest) {
        double[] p = mesh.positions();
        if (isVertex()) {
            dest[0] = p[3 * vertex];
            dest[1] = p[3 * vertex + 1];
            dest[2] = p[3 * vertex + 2];
            return dest;
        }
        int a = mesh.vertex(triangle, 0), b = mesh.vertex(triangle, 1), c = mesh.vertex(triangle, 2);
        for (int k = 0; k < 3; k++) dest[k] = b0 * p[3 * a + k] + b1 * p[3 * b + k] + b2 * p[3 * c + k];
        return dest;
    }

    /**
     * The mesh vertex nearest this point: itself for a vertex point, else the triangle corner
     * closest in 3D (this is how a contour path snaps its ends, see {@link ContourPath}).
     */
    public int nearestVertex(Mesh mesh) {
        if (isVertex()) return vertex;
        double[] q = position(mesh, new double[3]);
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int c = 0; c < 3; c++) {
            int v = mesh.vertex(triangle, c);
            double dx = mesh.x(v) - q[0], dy = mesh.y(v) - q[1], dz = mesh.z(v) - q[2];
            double d = dx * dx + dy * dy + dz * dz;
            if (d < bestD) { bestD = d; best = v; }
        }
        return best;
    }
}
