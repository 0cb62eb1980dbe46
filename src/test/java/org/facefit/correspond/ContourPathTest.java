package org.facefit.correspond;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.junit.jupiter.api.Test;

class ContourPathTest {
    static final double TOL_LENGTH = 1e-12;
    static final double SQRT2 = Math.sqrt(2);

    @Test
    void shortestPathAlongADiagonalUsesTheDiagonalEdges() {
        Mesh m = GridMeshes.grid(4);
        MeshTopology t = MeshTopology.of(m);
        int[] path = ContourPath.shortestPath(m, t, GridMeshes.id(4, 0, 0), GridMeshes.id(4, 3, 3));
        assertArrayEquals(new int[] {GridMeshes.id(4, 0, 0), GridMeshes.id(4, 1, 1), GridMeshes.id(4, 2, 2), GridMeshes.id(4, 3, 3)}, path);
    }

    @Test
    void pathLengthIsTheEdgeGraphDistance() {
        Mesh m = GridMeshes.grid(5);
        MeshTopology t = MeshTopology.of(m);
        // from (0,0) to (4,1): one diagonal step and three straight steps
        ContourPath p = ContourPath.throughVertices(m, t, new int[] {GridMeshes.id(5, 0, 0), GridMeshes.id(5, 4, 1)}, false);
        assertEquals(SQRT2 + 3, p.length(), TOL_LENGTH);
        assertEquals(5, p.size());
        assertEquals(0, p.featureIndex(0));
        assertEquals(4, p.featureIndex(1));
    }

    @Test
    void closedSquareLoopVisitsEachCornerOnceAndMeasuresThePerimeter() {
        Mesh m = GridMeshes.grid(4);
        MeshTopology t = MeshTopology.of(m);
        int[] corners = {GridMeshes.id(4, 1, 1), GridMeshes.id(4, 3, 1), GridMeshes.id(4, 3, 3), GridMeshes.id(4, 1, 3)};
        ContourPath p = ContourPath.throughVertices(m, t, corners, true);
        assertTrue(p.isClosed());
        assertEquals(8, p.size(), "4 corners and 4 edge midpoints, the start not repeated");
        assertEquals(8, p.length(), TOL_LENGTH);
        assertArrayEquals(new int[] {0, 2, 4, 6}, p.featureIndices());
        double[] s = p.arcLengths();
        assertEquals(9, s.length, "closed: one more arc length, back to the start");
        for (int k = 1; k < s.length; k++) assertTrue(s[k] > s[k - 1], "arc length increases");
        assertEquals(1.5, p.segmentParameter(3), TOL_LENGTH, "chain vertex 3 is halfway along segment 1");
        assertEquals(3.5, p.segmentParameter(7), TOL_LENGTH, "the closing segment runs back to the start");
    }

    @Test
    void triangleSurfacePointsSnapToTheirNearestCorner() {
        Mesh m = GridMeshes.grid(3);
        MeshTopology t = MeshTopology.of(m);
        // triangle 0 = (0,0),(1,0),(1,1); a point near (1,0)
        SurfacePoint a = SurfacePoint.onTriangle(0, 0.1, 0.8, 0.1);
        SurfacePoint b = SurfacePoint.ofVertex(GridMeshes.id(3, 3, 0));
        ContourPath p = ContourPath.through(m, t, List.of(a, b), false);
        assertEquals(GridMeshes.id(3, 1, 0), p.vertex(0));
        assertEquals(2, p.length(), TOL_LENGTH);
    }

    @Test
    void featurePointsOnTheSameVertexGiveAZeroLengthSegment() {
        Mesh m = GridMeshes.grid(3);
        MeshTopology t = MeshTopology.of(m);
        int v = GridMeshes.id(3, 1, 1);
        ContourPath p = ContourPath.throughVertices(m, t, new int[] {v, v, GridMeshes.id(3, 3, 1)}, false);
        assertEquals(3, p.size());
        assertEquals(0, p.featureIndex(1));
        assertEquals(1, p.segmentParameter(0), TOL_LENGTH, "a vertex shared by feature points 0 and 1 starts the non-empty segment 1");
    }

    @Test
    void unreachableVertexIsAClearError() {
        // two separate triangles
        Mesh m = Mesh.of(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0}, new int[] {0, 1, 2, 3, 4, 5});
        MeshTopology t = MeshTopology.of(m);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> ContourPath.shortestPath(m, t, 0, 4));
        assertTrue(e.getMessage().contains("cannot be reached"), e.getMessage());
    }
}
