package org.facefit.correspond;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.BitSet;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.junit.jupiter.api.Test;

class ContourRegionTest {
    @Test
    void squareLoopEnclosesItsEightTriangles() {
        Mesh m = GridMeshes.grid(4);
        MeshTopology t = MeshTopology.of(m);
        int[] corners = {GridMeshes.id(4, 1, 1), GridMeshes.id(4, 3, 1), GridMeshes.id(4, 3, 3), GridMeshes.id(4, 1, 3)};
        int[] loop = ContourPath.throughVertices(m, t, corners, true).vertices();
        BitSet inside = ContourRegion.leftOf(m, t, loop);
        assertEquals(8, inside.cardinality(), "2×2 squares of two triangles each");
        for (int tri = inside.nextSetBit(0); tri >= 0; tri = inside.nextSetBit(tri + 1)) {
            double cx = 0, cy = 0;
            for (int c = 0; c < 3; c++) { cx += m.x(m.vertex(tri, c)) / 3; cy += m.y(m.vertex(tri, c)) / 3; }
            assertTrue(cx > 1 && cx < 3 && cy > 1 && cy < 3, "triangle " + tri + " lies inside the square");
        }
        // the reversed loop has the outside on its left
        int[] reversed = new int[loop.length];
        for (int i = 0; i < loop.length; i++) reversed[i] = loop[loop.length - 1 - i];
        assertEquals(m.triangleCount() - 8, ContourRegion.leftOf(m, t, reversed).cardinality());
        assertEquals(inside, ContourRegion.rightOf(m, t, reversed));
    }

    @Test
    void faceBorderOfTheHeadEnclosesTheFaceOnItsRight() {
        Mesh head = org.facefit.data.EmbeddedData.genericHead();
        MeshTopology t = MeshTopology.of(head);
        HeadLandmarks lm = HeadLandmarks.embedded();
        BitSet face = ContourRegion.rightOf(head, t, lm.contour(FeatureContour.Name.FACE_BORDER).orElseThrow());
        for (int tri : t.vertexTriangles(lm.vertex("prn"))) assertTrue(face.get(tri), "the nose tip is inside the clockwise face border");
    }
}
