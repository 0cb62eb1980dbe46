package org.facefit.mesh.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Material;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Write → read gives back the same mesh (exactly where the format stores doubles). */
class MeshWriterRoundTripTest {
    /** Double.toString and PLY doubles both preserve every bit. */
    static final double TOL_EXACT = 0.0;
    /** PLY stores colours as 8-bit values. */
    static final double TOL_COLOR = 0.5 / 255;

    @TempDir
    Path dir;

    /** Per-corner texture coordinates of a mesh, #F×3×2, whatever their indexing. */
    private static double[] cornerUvs(Mesh m) {
        double[] out = new double[m.triangles().length * 2];
        for (int k = 0; k < m.triangles().length; k++) {
            int c = m.triangleTexCoords()[k];
            out[2 * k] = m.texCoords()[2 * c];
            out[2 * k + 1] = m.texCoords()[2 * c + 1];
        }
        return out;
    }

    private static Mesh smallMeshWithEverything() {
        double[] p = {0, 0, 0, 1, 0, 0, 1, 1, 0.1, 0, 1, 0.2};
        int[] t = {0, 1, 2, 0, 2, 3};
        double[] n = {0, 0, 1, 0.1, 0, 0.99, 0, 0.1, 0.99, 0.1, 0.1, 0.98};
        double[] c = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0.2, 0.4, 0.6};
        double[] uv = {0, 0, 1, 0, 1, 1, 0, 1};
        return Mesh.builder(p, t).normals(n, null).texCoords(uv, null).vertexColors(c)
                .triangleGroups(new int[] {0, 1}, List.of(new Mesh.Group("a", "MatA"), new Mesh.Group("b", null)))
                .materials(List.of(new Material("MatA", new double[] {0.5, 0.25, 1}, null)))
                .build();
    }

    @Test
    void headObjWithTextureRoundTrips() throws IOException {
        Mesh head = EmbeddedData.genericHead();
        Path obj = dir.resolve("head out.obj");
        MeshIO.writeObj(head, obj, "photo 1.png");
        MeshReadResult r = MeshIO.readWithWarnings(obj);
        Mesh back = r.mesh();
        assertTrue(r.warnings().isEmpty(), r.warnings().toString());
        assertArrayEquals(head.positions(), back.positions(), TOL_EXACT);
        assertArrayEquals(head.triangles(), back.triangles());
        assertArrayEquals(cornerUvs(head), cornerUvs(back), TOL_EXACT);
        assertTrue(Files.exists(dir.resolve("head out.mtl")));
        assertTrue(!back.materials().isEmpty());
        for (Material m : back.materials()) assertEquals("photo 1.png", m.diffuseTexture());
    }

    @Test
    void objKeepsNormalsColoursGroupsAndMaterials() throws IOException {
        Mesh m = smallMeshWithEverything();
        Path obj = dir.resolve("m.obj");
        MeshIO.write(m, obj);
        Mesh back = MeshIO.read(obj);
        assertArrayEquals(m.positions(), back.positions(), TOL_EXACT);
        assertArrayEquals(m.normals(), back.normals(), TOL_EXACT);
        assertArrayEquals(m.vertexColors(), back.vertexColors(), TOL_EXACT);
        assertArrayEquals(cornerUvs(m), cornerUvs(back), TOL_EXACT);
        assertEquals(m.groups(), back.groups());
        assertArrayEquals(m.triangleGroups(), back.triangleGroups());
        assertArrayEquals(new double[] {0.5, 0.25, 1}, back.materials().get(0).diffuseColor(), TOL_EXACT);
    }

    private void plyRoundTrip(PlyWriter.Encoding enc) throws IOException {
        Mesh m = smallMeshWithEverything();
        Path f = dir.resolve("m-" + enc + ".ply");
        PlyWriter.write(m, f, enc);
        Mesh back = MeshIO.read(f);
        assertArrayEquals(m.positions(), back.positions(), TOL_EXACT);
        assertArrayEquals(m.triangles(), back.triangles());
        assertArrayEquals(m.normals(), back.normals(), TOL_EXACT);
        assertArrayEquals(m.texCoords(), back.texCoords(), TOL_EXACT);
        assertArrayEquals(m.vertexColors(), back.vertexColors(), TOL_COLOR);

        // the head has UV seams: per-corner texcoord lists
        Mesh head = EmbeddedData.genericHead();
        Path h = dir.resolve("head-" + enc + ".ply");
        PlyWriter.write(head, h, enc);
        Mesh hb = MeshIO.read(h);
        assertArrayEquals(head.positions(), hb.positions(), TOL_EXACT);
        assertArrayEquals(head.triangles(), hb.triangles());
        assertArrayEquals(cornerUvs(head), cornerUvs(hb), TOL_EXACT);
    }

    @Test
    void plyAsciiRoundTrips() throws IOException {
        plyRoundTrip(PlyWriter.Encoding.ASCII);
    }

    @Test
    void plyBinaryRoundTrips() throws IOException {
        plyRoundTrip(PlyWriter.Encoding.BINARY_LITTLE_ENDIAN);
    }

    @Test
    void writesReplaceAtomicallyWithoutLeftovers() throws IOException {
        Path f = dir.resolve("x.ply");
        MeshIO.write(smallMeshWithEverything(), f);
        MeshIO.write(Mesh.of(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0}, new int[] {0, 1, 2}), f);
        assertEquals(3, MeshIO.read(f).vertexCount());
        try (var s = Files.list(dir)) {
            assertEquals(List.of(f), s.toList(), "no temporary files remain");
        }
    }
}
