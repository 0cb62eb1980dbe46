package org.facefit.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.facefit.data.EmbeddedData;
import org.junit.jupiter.api.Test;

/** The embedded head is what the data README says it is. */
class EmbeddedHeadTest {
    @Test
    void headHasDocumentedCountsAndFourBoundaryLoops() {
        Mesh head = EmbeddedData.genericHead();
        assertEquals(3260, head.vertexCount());
        assertEquals(2 * 3194, head.triangleCount(), "3,194 quads, each split into two triangles");
        assertTrue(head.hasTexCoords());
        List<int[]> loops = MeshTopology.of(head).boundaryLoops();
        assertEquals(4, loops.size(), "neck cut, mouth opening, two eye openings");
    }
}
