package org.facefit.render;

import org.facefit.mesh.Bounds;
import static org.junit.jupiter.api.Assertions.*;

import java.util.Arrays;
import java.util.Random;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.joml.Matrix4f;
import org.joml.Vector3d;
import org.junit.jupiter.api.Test;

/** The cluster builder and the culling bounds of {@link SurfaceClusters}, without a display. */
class SurfaceClustersTest {
    /** Float slack when checking that a sphere holds its vertices (relative to the radius, plus absolute). */
    static final double TOL_CONTAIN = 1e-5;
    /** Random eyes tried per mesh in the conservativeness checks. */
    static final int EYES = 200;

    /** A closed, outward-facing octahedron, Loop-subdivided {@code levels} times (a smooth closed blob). */
    static Mesh blob(int levels) {
        double[] p = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
        int[] t = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
        return Subdivision.loop(Mesh.builder(p, t).build(), levels);
    }

    static SurfaceClusters clusters(Mesh m, float[][] positionsOut) {
        IndexedLayout l = IndexedLayout.of(m, null);
        float[] p = l.positions(m, null);
        positionsOut[0] = p;
        SurfaceClusters c = new SurfaceClusters(l.indices, p, l.vertexOf);
        c.refresh(p);
        return c;
    }

    @Test
    void clustersHoldEveryTriangleOnceWithItsWinding() {
        Mesh m = Subdivision.loop(EmbeddedData.genericHead(), 1);
        IndexedLayout l = IndexedLayout.of(m, null);
        SurfaceClusters c = new SurfaceClusters(l.indices, l.positions(m, null), l.vertexOf);
        assertEquals(l.indices.length, c.indices.length);
        String[] before = triangles(l.indices), after = triangles(c.indices);
        Arrays.sort(before);
        Arrays.sort(after);
        assertArrayEquals(before, after, "the same triangles, each corner order kept up to rotation");
        assertEquals(0, c.first[0]);
        assertEquals(l.indices.length / 3, c.first[c.clusterCount()]);
        for (int k = 0; k < c.clusterCount(); k++) {
            int size = c.first[k + 1] - c.first[k];
            assertTrue(size >= 1 && size <= SurfaceClusters.TRIANGLES_PER_CLUSTER, "cluster " + k + " has " + size + " triangles");
        }
    }

    /** Triangles as strings rotated to start at the smallest index (winding kept). */
    private static String[] triangles(int[] ix) {
        String[] out = new String[ix.length / 3];
        for (int t = 0; t < out.length; t++) {
            int a = ix[3 * t], b = ix[3 * t + 1], c = ix[3 * t + 2];
            int r = a <= b && a <= c ? 0 : (b <= c ? 1 : 2);
            int[] v = {a, b, c};
            out[t] = v[r] + "," + v[(r + 1) % 3] + "," + v[(r + 2) % 3];
        }
        return out;
    }

    @Test
    void spheresHoldTheirVerticesAndConesTheirNormals() {
        float[][] pos = new float[1][];
        SurfaceClusters c = clusters(Subdivision.loop(EmbeddedData.genericHead(), 1), pos);
        checkBounds(c, pos[0]);
    }

    private static void checkBounds(SurfaceClusters c, float[] p) {
        for (int k = 0; k < c.clusterCount(); k++) {
            double r = c.spheres[4 * k + 3];
            for (int i = 3 * c.first[k]; i < 3 * c.first[k + 1]; i++) {
                int v = 3 * c.indices[i];
                double d = Math.sqrt(sq(p[v] - c.spheres[4 * k]) + sq(p[v + 1] - c.spheres[4 * k + 1]) + sq(p[v + 2] - c.spheres[4 * k + 2]));
                assertTrue(d <= r * (1 + TOL_CONTAIN) + TOL_CONTAIN, "vertex outside the sphere of cluster " + k);
            }
            double cos = c.cones[4 * k + 3];
            if (cos <= 0) continue;
            for (int t = c.first[k]; t < c.first[k + 1]; t++) {
                double[] n = normal(c.indices, p, t);
                double dot = n[0] * c.cones[4 * k] + n[1] * c.cones[4 * k + 1] + n[2] * c.cones[4 * k + 2];
                assertTrue(dot >= cos - TOL_CONTAIN, "normal outside the cone of cluster " + k + ": " + dot + " < " + cos);
            }
        }
    }

    @Test
    void aClusterCountsAsBackFacingOnlyWhenEveryTriangleFacesAway() {
        float[][] pos = new float[1][];
        Mesh m = Subdivision.loop(EmbeddedData.genericHead(), 1);
        SurfaceClusters c = clusters(m, pos);
        float[] p = pos[0];
        Random rnd = new Random(7);
        int backClusters = 0;
        for (int e = 0; e < EYES; e++) {
            // Eyes on a sphere around the head, 2–8 units from its centre (the head is ≈2.4 tall).
            double dist = 2 + 6 * rnd.nextDouble();
            Vector3d dir = new Vector3d(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian()).normalize(dist);
            float ex = (float) dir.x, ey = (float) (dir.y + 7.3), ez = (float) (dir.z + 0.6);
            for (int k = 0; k < c.clusterCount(); k++) {
                if (!c.backFacing(k, ex, ey, ez)) continue;
                backClusters++;
                for (int t = c.first[k]; t < c.first[k + 1]; t++) {
                    int a = 3 * c.indices[3 * t];
                    double[] n = normal(c.indices, p, t);
                    double facing = n[0] * (ex - p[a]) + n[1] * (ey - p[a + 1]) + n[2] * (ez - p[a + 2]);
                    assertTrue(facing < 0, "triangle " + t + " of back-facing cluster " + k + " faces the eye");
                }
            }
        }
        assertTrue(backClusters > EYES, "the test saw back-facing clusters (" + backClusters + ")");
    }

    @Test
    void onAClosedMeshEveryFrontFacingTriangleInTheViewIsDrawnAndTheBackHalfIsNot() {
        float[][] pos = new float[1][];
        Mesh m = blob(4);
        SurfaceClusters c = clusters(m, pos);
        assertEquals(0, c.loopCount(), "a closed mesh has no boundary");
        float[] p = pos[0];
        Camera cam = new Camera().fit(Bounds.of(m)).angles(0.4, 0.3);
        Matrix4f vp = cam.projectionMatrix(400, 300, new Matrix4f()).mul(cam.viewMatrix(new Matrix4f()));
        Vector3d eye = cam.eye(new Vector3d());
        int[] rf = new int[c.clusterCount()], rc = new int[c.clusterCount()];
        int ranges = c.cull(vp, (float) eye.x, (float) eye.y, (float) eye.z, rf, rc);
        boolean[] drawn = new boolean[c.indices.length / 3];
        for (int k = 0; k < ranges; k++) Arrays.fill(drawn, rf[k], rf[k] + rc[k], true);
        int front = 0, drawnCount = 0;
        for (int t = 0; t < drawn.length; t++) {
            int a = 3 * c.indices[3 * t];
            double[] n = normal(c.indices, p, t);
            boolean faces = n[0] * (eye.x - p[a]) + n[1] * (eye.y - p[a + 1]) + n[2] * (eye.z - p[a + 2]) > 0;
            if (faces) {
                front++;
                assertTrue(drawn[t], "front-facing triangle " + t + " culled");
            }
            if (drawn[t]) drawnCount++;
        }
        assertEquals(drawnCount, c.visibleTriangles());
        // The whole blob is in view; about half faces away. Narrow cones cull most of that half.
        assertTrue(drawnCount < drawn.length - drawn.length / 4, drawnCount + " of " + drawn.length + " drawn, " + front + " facing the eye");
    }

    @Test
    void anEyeInsideTheMeshCullsNothingByFacing() {
        float[][] pos = new float[1][];
        Mesh m = blob(3);
        SurfaceClusters c = clusters(m, pos);
        // From the centre every triangle faces away, and every one shows.
        Camera cam = new Camera().target(0, 0, 0).distance(0.01).angles(0, 0);
        Matrix4f vp = cam.projectionMatrix(400, 300, new Matrix4f()).mul(cam.viewMatrix(new Matrix4f()));
        Vector3d eye = cam.eye(new Vector3d());
        int[] rf = new int[c.clusterCount()], rc = new int[c.clusterCount()];
        c.cull(vp, (float) eye.x, (float) eye.y, (float) eye.z, rf, rc);
        int inFrustum = 0;
        org.joml.FrustumIntersection f = new org.joml.FrustumIntersection(vp, true);
        for (int k = 0; k < c.clusterCount(); k++) {
            if (f.testSphere(c.spheres[4 * k], c.spheres[4 * k + 1], c.spheres[4 * k + 2], c.spheres[4 * k + 3])) inFrustum += c.first[k + 1] - c.first[k];
        }
        assertEquals(inFrustum, c.visibleTriangles(), "inside, only the frustum culls");
        assertTrue(inFrustum < m.triangleCount(), "the frustum does cull from inside (" + inFrustum + " of " + m.triangleCount() + ")");
    }

    @Test
    void theHeadHasFourOpeningsAndAGridOne() {
        // Neck, both eyes and the mouth (visible in the renders as the openings of the embedded head).
        float[][] pos = new float[1][];
        assertEquals(4, clusters(EmbeddedData.genericHead(), pos).loopCount());
        double[] p = new double[3 * 16];
        for (int j = 0; j < 4; j++) for (int i = 0; i < 4; i++) { p[3 * (4 * j + i)] = i; p[3 * (4 * j + i) + 1] = j; }
        int[] t = new int[3 * 18];
        int k = 0;
        for (int j = 0; j < 3; j++) {
            for (int i = 0; i < 3; i++) {
                int a = 4 * j + i;
                t[k++] = a; t[k++] = a + 1; t[k++] = a + 5;
                t[k++] = a; t[k++] = a + 5; t[k++] = a + 4;
            }
        }
        assertEquals(1, clusters(Mesh.builder(p, t).build(), pos).loopCount());
    }

    @Test
    void refreshRecomputesTheClustersOfMovedVerticesOnly() {
        float[][] pos = new float[1][];
        Mesh m = blob(4);
        SurfaceClusters c = clusters(m, pos);
        float[] p = pos[0].clone();
        float[] spheresBefore = c.spheres.clone();
        int v = c.indices[0];
        p[3 * v] += 0.5f;
        c.refresh(p);
        checkBounds(c, p);
        int changed = 0;
        for (int k = 0; k < c.clusterCount(); k++) {
            boolean uses = false;
            for (int i = 3 * c.first[k]; i < 3 * c.first[k + 1]; i++) uses |= c.indices[i] == v;
            boolean same = Arrays.equals(spheresBefore, 4 * k, 4 * k + 4, c.spheres, 4 * k, 4 * k + 4);
            if (!uses) assertTrue(same, "cluster " + k + " without the moved vertex kept its sphere");
            if (!same) changed++;
        }
        assertTrue(changed >= 1, "the moved vertex's cluster grew");
    }

    private static double[] normal(int[] ix, float[] p, int t) {
        int a = 3 * ix[3 * t], b = 3 * ix[3 * t + 1], c = 3 * ix[3 * t + 2];
        double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        return new double[] {nx / len, ny / len, nz / len};
    }

    private static double sq(double x) { return x * x; }
}
