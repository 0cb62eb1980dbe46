package org.facefit.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.data.EmbeddedData;
import org.junit.jupiter.api.Test;

/** VertexNormals, Bounds, TriangleGeometry and ConnectedComponents on meshes whose answers are known. */
class GeometryHelpersTest {
    static final double TOL = 1e-12;

    @Test
    void octahedronNormalsPointAlongTheVertices() {
        Mesh m = TestMeshes.octahedron();
        double[] n = VertexNormals.compute(m);
        // By symmetry each vertex normal is the vertex direction (the vertices are unit vectors).
        for (int i = 0; i < n.length; i++) assertEquals(m.positions()[i], n[i], TOL);
    }

    @Test
    void flatGridNormalsAreUpAndIgnoreTriangulation() {
        Mesh g = TestMeshes.grid(4);
        double[] n = VertexNormals.compute(g);
        for (int v = 0; v < g.vertexCount(); v++) {
            assertEquals(0, n[3 * v], TOL);
            assertEquals(0, n[3 * v + 1], TOL);
            assertEquals(1, n[3 * v + 2], TOL);
        }
    }

    @Test
    void headNormalsPointOutwardOnAverage() {
        Mesh head = EmbeddedData.genericHead();
        double[] n = VertexNormals.compute(head);
        double[] c = Bounds.of(head).centre();
        int outward = 0;
        for (int v = 0; v < head.vertexCount(); v++) {
            double d = (head.x(v) - c[0]) * n[3 * v] + (head.y(v) - c[1]) * n[3 * v + 1] + (head.z(v) - c[2]) * n[3 * v + 2];
            if (d > 0) outward++;
            assertEquals(1, Math.sqrt(n[3 * v] * n[3 * v] + n[3 * v + 1] * n[3 * v + 1] + n[3 * v + 2] * n[3 * v + 2]), TOL);
        }
        // A head is star-shaped around its box centre for most of its surface (not inside mouth and eye sockets).
        assertTrue(outward > 0.9 * head.vertexCount(), outward + " of " + head.vertexCount());
    }

    @Test
    void boundsSkipNonFiniteVertices() {
        Bounds b = Bounds.of(new double[] {0, 0, 0, Double.NaN, 7, 7, 3, 4, 12});
        assertEquals(3, b.maxX(), TOL);
        assertEquals(13, b.diagonal(), TOL);
        assertEquals(6, b.centre()[2], TOL);
        assertTrue(Bounds.of(new double[] {Double.NaN, 0, 0}).isEmpty());
    }

    @Test
    void boundsCentreRadiusEmptyAndInvalid() {
        Bounds b = new Bounds(-1, 0, 2, 3, 2, 6);
        assertEquals(1, b.centreX(), TOL);
        assertEquals(1, b.centreY(), TOL);
        assertEquals(4, b.centreZ(), TOL);
        assertEquals(3, b.radius(), TOL); // half the diagonal sqrt(16 + 4 + 16) = 6
        assertEquals(Bounds.EMPTY, Bounds.of(new double[0]));
        assertTrue(Double.isNaN(Bounds.EMPTY.sizeX()));
        assertEquals(0, Bounds.of(new double[] {1, 2, 3}).diagonal(), TOL);
        assertThrows(IllegalArgumentException.class, () -> new Bounds(1, 0, 0, 0, 1, 1), "min > max");
        assertThrows(IllegalArgumentException.class, () -> new Bounds(Double.NaN, 0, 0, 1, 1, 1), "NaN in a non-empty box");
    }

    @Test
    void triangleAreaNormalAngles() {
        double[] x = {0, 0, 0, 3, 0, 0, 0, 4, 0};
        int[] t = {0, 1, 2};
        assertEquals(6, TriangleGeometry.area(x, t, 0), TOL);
        double[] n = TriangleGeometry.normal(x, t, 0, new double[3]);
        assertEquals(1, n[2], TOL);
        double[] a = TriangleGeometry.angles(x, t, 0, new double[3]);
        assertEquals(Math.PI / 2, a[0], TOL);
        assertEquals(Math.atan2(4, 3), a[1], TOL);
        assertEquals(Math.PI, a[0] + a[1] + a[2], TOL);
        // Unit octahedron: volume 4/3, area 8 · (√3/2).
        Mesh o = TestMeshes.octahedron();
        assertEquals(4.0 / 3, TriangleGeometry.signedVolume(o.positions(), o.triangles(), null), TOL);
        assertEquals(4 * Math.sqrt(3), TriangleGeometry.totalArea(o), TOL);
    }

    @Test
    void componentsByTrianglesAndVertices() {
        // A bow-tie is two triangle components but one vertex component; vertex 5 is isolated.
        double[] x = {0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0, 9, 9, 9};
        MeshTopology topo = MeshTopology.of(Mesh.of(x, new int[] {0, 1, 2, 0, 3, 4}));
        ConnectedComponents byT = ConnectedComponents.ofTriangles(topo), byV = ConnectedComponents.ofVertices(topo);
        assertEquals(2, byT.count());
        assertEquals(0, byT.label(0));
        assertEquals(1, byT.label(1));
        assertEquals(2, byV.count(), "the pinched pair plus the isolated vertex");
        assertEquals(5, byV.size(0));
        assertEquals(1, byV.label(5));
    }
}
