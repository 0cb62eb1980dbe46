package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.Map;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/** Caps behind the default head's mouth and eye openings: closed, consistently oriented, textured from the openings' UVs. */
class OpeningCapsTest {
    @Test
    void capsCloseTheMouthAndEyesFacingOutAndCarryTheLoopUvs() {
        Mesh head = EmbeddedData.genericHead();
        MappingSession s = new MappingSession(Project.defaultProject(), head, 512, 512).untangle(false);
        double[] uv = s.solve();
        boolean[] inFace = new boolean[head.vertexCount()];
        int[] tris = head.triangles();
        for (int t : s.snapshot().regionTriangles()) for (int c = 0; c < 3; c++) inFace[tris[3 * t + c]] = true;
        OpeningCaps.Result r = OpeningCaps.build(head, uv, inFace);
        assertEquals(3, r.openings(), "mouth and two eyes");
        Mesh m = r.mesh();
        assertEquals(4, MeshTopology.of(head).boundaryLoops().size(), "the head: neck cut, mouth, two eyes");
        assertEquals(1, MeshTopology.of(m).boundaryLoops().size(), "with caps only the neck cut stays open");
        // consistent orientation: no directed edge is used twice
        Map<Long, Integer> directed = new HashMap<>();
        int[] mt = m.triangles();
        for (int t = 0; t < mt.length; t += 3) {
            for (int j = 0; j < 3; j++) {
                long key = (long) mt[t + j] * m.vertexCount() + mt[t + (j + 1) % 3];
                assertTrue(directed.put(key, t / 3) == null, "directed edge used by two triangles: orientation flips at triangle " + t / 3);
            }
        }
        // the caps' UVs stay inside the UV box of the openings' vertices
        double[] tc = m.texCoords();
        double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
        for (int[] loop : MeshTopology.of(head).boundaryLoops()) {
            boolean face = true;
            for (int v : loop) face &= inFace[v];
            if (!face) continue;
            for (int v : loop) { lo = Math.min(lo, uv[2 * v]); hi = Math.max(hi, uv[2 * v]); }
        }
        for (int v = head.vertexCount(); v < m.vertexCount(); v++) {
            assertTrue(tc[2 * v] >= lo && tc[2 * v] <= hi, "cap vertex " + v + " u " + tc[2 * v]);
        }
    }
}
