package org.facefit.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.ValidationReport.Kind;
import org.junit.jupiter.api.Test;

class MeshRepairTest {
    /** Positions are copied, never recomputed: exact equality is the right check. */
    static final double TOL_EXACT = 0;
    static final double TOL_VOLUME = 1e-12;

    @Test
    void cleanMeshIsLeftAlone() {
        Mesh m = TestMeshes.tetrahedron();
        MeshRepair.Result r = MeshRepair.repair(m);
        assertFalse(r.changed(), String.join("; ", r.actions()));
        assertArrayEquals(m.triangles(), r.mesh().triangles());
        assertArrayEquals(m.positions(), r.mesh().positions(), TOL_EXACT);
    }

    @Test
    void headNeedsNoRepair() {
        assertFalse(MeshRepair.repair(EmbeddedData.genericHead()).changed());
    }

    @Test
    void dropsBadTrianglesAndReindexesUvsAndGroups() {
        double[] x = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 5, 5, 5, Double.NaN, 0, 0, 1, 1, 0};
        int[] t = {0, 1, 2, 0, 1, 3, 1, 1, 2, 2, 1, 0, 1, 6, 2, 1, 5, 6};
        // Per-corner UVs: corner k of triangle f gets UV index 3f + k, value (f, k).
        double[] uv = new double[2 * 18];
        int[] tuv = new int[18];
        for (int c = 0; c < 18; c++) { tuv[c] = c; uv[2 * c] = c / 3; uv[2 * c + 1] = c % 3; }
        int[] groups = {0, 0, 1, 1, 1, 0};
        Mesh m = Mesh.builder(x, t).texCoords(uv, tuv)
                .triangleGroups(groups, List.of(new Mesh.Group("a", null), new Mesh.Group("b", "skin"))).build();
        MeshRepair.Result r = MeshRepair.repair(m);
        Mesh out = r.mesh();
        assertEquals(2, out.triangleCount(), String.join("; ", r.actions()));
        assertEquals(4, out.vertexCount(), "vertices 3 (only in a zero-area triangle), 4 (unreferenced), 5 (NaN) removed");
        assertTrue(MeshValidation.validate(out).isClean(), MeshValidation.validate(out).summary());
        assertEquals(5, r.actions().size(), String.join("; ", r.actions()));
        assertTrue(r.actions().get(0).contains("1 triangle touching a NaN/Inf vertex"), r.actions().get(0));
        // Surviving triangles are original 0 and 4, in order, with their groups, UVs and source faces.
        assertArrayEquals(new int[] {0, 0}, new int[] {out.triangleGroups()[0], out.triangleSourceFaces()[0]});
        assertArrayEquals(new int[] {1, 4}, new int[] {out.triangleGroups()[1], out.triangleSourceFaces()[1]});
        assertEquals(6, out.texCoords().length / 2, "unused UVs are dropped too");
        for (int c = 0; c < 6; c++) {
            int f = c < 3 ? 0 : 4;
            assertEquals(f, out.texCoords()[2 * out.triangleTexCoords()[c]], TOL_EXACT);
            assertEquals(c % 3, out.texCoords()[2 * out.triangleTexCoords()[c] + 1], TOL_EXACT);
        }
        // Vertex 6 became vertex 3, same position.
        assertEquals(1, out.x(3), TOL_EXACT);
        assertEquals(1, out.y(3), TOL_EXACT);
        assertEquals(3, out.vertex(1, 1));
    }

    @Test
    void insideOutClosedMeshIsTurnedOutward() {
        Mesh m = TestMeshes.flipped(TestMeshes.octahedron(), 0, 1, 2, 3, 4, 5, 6, 7);
        assertTrue(TriangleGeometry.signedVolume(m.positions(), m.triangles(), null) < 0);
        MeshRepair.Result r = MeshRepair.repair(m);
        assertEquals(0, MeshValidation.validate(r.mesh()).count(Kind.INCONSISTENT_ORIENTATION));
        // An octahedron with unit vertices has volume 4/3.
        assertEquals(4.0 / 3, TriangleGeometry.signedVolume(r.mesh().positions(), r.mesh().triangles(), null), TOL_VOLUME);
        assertTrue(r.actions().get(0).contains("turned outward"), r.actions().get(0));
    }

    @Test
    void mixedClosedMeshBecomesConsistentAndOutward() {
        // Most triangles flipped: majority would keep them, but a closed surface is turned outward.
        Mesh m = TestMeshes.flipped(TestMeshes.octahedron(), 0, 1, 2, 3, 4);
        MeshRepair.Result r = MeshRepair.repair(m);
        assertTrue(MeshValidation.validate(r.mesh()).isClean());
        assertEquals(4.0 / 3, TriangleGeometry.signedVolume(r.mesh().positions(), r.mesh().triangles(), null), TOL_VOLUME);
    }

    @Test
    void openMeshKeepsTheMajorityOrientation() {
        Mesh grid = TestMeshes.grid(5);
        Mesh m = Mesh.builder(grid.positions().clone(), TestMeshes.flipped(grid, 3, 9).triangles()).texCoords(grid.texCoords().clone(), grid.triangleTexCoords().clone()).build();
        MeshRepair.Result r = MeshRepair.repair(m);
        assertTrue(MeshValidation.validate(r.mesh()).isClean());
        assertArrayEquals(grid.triangles(), r.mesh().triangles(), "the two odd triangles are flipped back");
        assertTrue(r.actions().get(0).startsWith("flipped 2 triangles"), r.actions().get(0));
    }

    @Test
    void flippingKeepsUvCornersWithTheirVertices() {
        Mesh grid = TestMeshes.grid(3);
        int[] t = TestMeshes.flipped(grid, 1).triangles();
        Mesh m = Mesh.builder(grid.positions().clone(), t).texCoords(grid.texCoords().clone(), t.clone()).build();
        Mesh out = MeshRepair.repair(m).mesh();
        assertArrayEquals(out.triangles(), out.triangleTexCoords(), "per-vertex UVs stay per vertex after the flip");
    }

    @Test
    void moebiusStripIsReportedNonOrientable() {
        MeshRepair.Result r = MeshRepair.repair(TestMeshes.moebius(12));
        assertTrue(r.actions().stream().anyMatch(a -> a.contains("non-orientable")), String.join("; ", r.actions()));
        assertEquals(1, MeshValidation.validate(r.mesh()).count(Kind.INCONSISTENT_ORIENTATION),
                "a breadth-first orientation leaves exactly one edge where the half twist closes");
    }

    @Test
    void twoComponentsAreOrientedSeparately() {
        Mesh a = TestMeshes.tetrahedron(), b = TestMeshes.flipped(TestMeshes.octahedron(), 0, 1, 2, 3, 4, 5, 6, 7);
        double[] x = new double[a.positions().length + b.positions().length];
        System.arraycopy(a.positions(), 0, x, 0, a.positions().length);
        for (int i = 0; i < b.positions().length; i++) x[a.positions().length + i] = b.positions()[i] + (i % 3 == 0 ? 10 : 0);
        int[] t = new int[a.triangles().length + b.triangles().length];
        System.arraycopy(a.triangles(), 0, t, 0, a.triangles().length);
        for (int i = 0; i < b.triangles().length; i++) t[a.triangles().length + i] = b.triangles()[i] + a.vertexCount();
        MeshRepair.Result r = MeshRepair.repair(Mesh.of(x, t));
        Mesh out = r.mesh();
        assertArrayEquals(a.triangles(), java.util.Arrays.copyOf(out.triangles(), a.triangles().length), "the outward tetrahedron is untouched");
        assertEquals(2, MeshValidation.validate(out).componentCount());
        assertTrue(TriangleGeometry.signedVolume(out.positions(), out.triangles(), null) > 0);
    }
}
