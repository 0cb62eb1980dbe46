package org.facefit.mesh.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Every mesh writer refuses NaN and infinite values with one line naming the element; the old file stays. */
class FiniteValuesTest {
    @TempDir
    Path dir;

    private static Mesh quad(double[] positions, double[] uv) {
        int[] tri = {0, 1, 2, 0, 2, 3};
        return Mesh.builder(positions, tri).texCoords(uv, tri.clone()).build();
    }

    private static final double[] POS = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    private static final double[] UV = {0, 0, 1, 0, 1, 1, 0, 1};

    private void assertRefused(Mesh mesh, String ext, String element) throws IOException {
        Path f = dir.resolve("m." + ext);
        Files.writeString(f, "old");
        IOException e = assertThrows(IOException.class, () -> MeshIO.write(mesh, f));
        String m = e.getMessage();
        assertTrue(m.startsWith(f.toString()) && m.contains(element), m);
        assertEquals(1, m.lines().count(), m);
        assertEquals("old", Files.readString(f), "the old file stays as it was");
    }

    @Test
    void everyWriterRefusesANaNVertex() throws IOException {
        double[] p = POS.clone();
        p[4] = Double.NaN;
        for (String ext : new String[] {"obj", "ply", "stl", "glb"}) assertRefused(quad(p, UV), ext, "vertex 2 has the value NaN");
    }

    @Test
    void anInfiniteTextureCoordinateIsRefused() throws IOException {
        double[] uv = UV.clone();
        uv[5] = Double.POSITIVE_INFINITY;
        for (String ext : new String[] {"obj", "ply", "glb"}) {
            assertRefused(quad(POS, uv), ext, "texture coordinate (vt) 3 has the value Infinity");
        }
        Path obj = dir.resolve("textured.obj");
        IOException e = assertThrows(IOException.class, () -> MeshIO.writeObj(quad(POS, uv), obj, "t.png"));
        assertTrue(e.getMessage().contains("texture coordinate (vt) 3"), e.getMessage());
        assertTrue(!Files.exists(obj) && !Files.exists(dir.resolve("textured.mtl")), "nothing written");
    }

    @Test
    void finiteMeshesAreWritten() throws IOException {
        Path f = dir.resolve("ok.obj");
        MeshIO.write(quad(POS, UV), f);
        assertEquals(4, MeshIO.read(f).vertexCount());
    }
}
