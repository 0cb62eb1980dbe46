package org.facefit.ui.view;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.texture.OpeningCaps;
import org.junit.jupiter.api.Test;

/** The view's capped head follows the editor's head: positions and UVs as {@code map} builds them, after every change. */
class CappedHeadTest {
    static final double TOL = 1e-12;

    @Test
    void drawnHeadFollowsTheHeadsPositionsAndUvs() {
        Mesh head = EmbeddedData.genericHead();
        MappingSession s = new MappingSession(Project.defaultProject(), head, 512, 512).untangle(false);
        double[] uv = s.solve();
        boolean[] inFace = OpeningCaps.faceVertices(head, s.snapshot().regionTriangles());
        CappedHead c = new CappedHead(OpeningCaps.plan(head, inFace), head);
        Mesh drawn = c.sync();
        Mesh built = OpeningCaps.build(head, uv, inFace).mesh();
        assertArrayEquals(built.positions(), drawn.positions(), TOL, "as map builds it");
        assertArrayEquals(built.texCoords(), drawn.texCoords(), TOL);
        assertArrayEquals(built.triangles(), drawn.triangles());
        long version = drawn.positionsVersion();
        assertEquals(drawn, c.sync(), "the same mesh");
        assertEquals(version, drawn.positionsVersion(), "nothing changed: nothing rewritten");
        // the head deforms (a drag writes its positions) and is remapped
        double[] p = head.positions();
        for (int i = 0; i < p.length; i += 3) p[i + 2] += 0.01 * p[i];
        head.markPositionsChanged();
        double[] uv2 = s.uvs();
        c.sync();
        assertNotEquals(version, drawn.positionsVersion(), "the drawn mesh is rewritten");
        Mesh rebuilt = OpeningCaps.build(head, uv2, inFace).mesh();
        assertArrayEquals(rebuilt.positions(), drawn.positions(), TOL, "the caps follow the deformed openings");
        assertArrayEquals(rebuilt.texCoords(), c.copy().texCoords(), TOL, "an export copy is the same head");
    }
}
