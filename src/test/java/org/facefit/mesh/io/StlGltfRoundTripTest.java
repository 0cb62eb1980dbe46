package org.facefit.mesh.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Base64;
import java.util.Locale;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * STL and glTF round trips of the embedded head: the same vertices after welding, the same
 * triangles, the same boundary loops, UVs and the texture kept (glTF), and content sniffing that does
 * not trust the extension.
 */
class StlGltfRoundTripTest {
    /** Positions pass through 32-bit floats in both formats. */
    static final double TOL_FLOAT32 = 1e-6;
    /** UVs in 0–1 through 32-bit floats (and v flipped). */
    static final double TOL_UV = 1e-6;

    static Mesh head;
    @TempDir
    Path dir;

    @BeforeAll
    static void load() {
        head = EmbeddedData.genericHead();
    }

    static InterleavedU8 checker() {
        InterleavedU8 img = Rgba.create(64, 32);
        for (int y = 0; y < img.height; y++) {
            for (int x = 0; x < img.width; x++) Rgba.setRgb(img, x, y, 4 * x, 8 * y, ((x / 8 + y / 8) & 1) * 255);
        }
        return img;
    }

    /** Every triangle of {@code b} has the corner positions of the same triangle of {@code a}. */
    static void assertSameTriangles(Mesh a, Mesh b, double tol) {
        assertEquals(a.triangleCount(), b.triangleCount(), "triangles");
        for (int t = 0; t < a.triangleCount(); t++) {
            for (int c = 0; c < 3; c++) {
                int va = a.vertex(t, c), vb = b.vertex(t, c);
                assertEquals(a.x(va), b.x(vb), tol);
                assertEquals(a.y(va), b.y(vb), tol);
                assertEquals(a.z(va), b.z(vb), tol);
            }
        }
    }

    @Test
    void stlRoundTripWeldsTheHeadBackToItsVertices() throws IOException {
        Path f = dir.resolve("head.stl");
        MeshIO.write(head, f);
        assertEquals(84 + 50L * head.triangleCount(), Files.size(f));
        MeshReadResult r = MeshIO.readWithWarnings(f);
        Mesh m = r.mesh();
        assertEquals(head.vertexCount(), m.vertexCount(), "vertices after welding");
        assertSameTriangles(head, m, TOL_FLOAT32);
        assertArrayEquals(MeshTopology.of(head).boundaryLoops().stream().mapToInt(l -> l.length).sorted().toArray(),
                MeshTopology.of(m).boundaryLoops().stream().mapToInt(l -> l.length).sorted().toArray(), "boundary loops");
        assertTrue(r.warnings().isEmpty(), r.warnings().toString());
    }

    @Test
    void asciiStlIsReadAndWelded() throws IOException {
        Path f = dir.resolve("square.txt");
        Files.writeString(f, "solid square\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n"
                + "  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n"
                + "  endloop\n endfacet\nendsolid square\n");
        assertEquals(MeshIO.Format.STL, MeshIO.sniff(f));
        Mesh m = MeshIO.read(f);
        assertEquals(4, m.vertexCount());
        assertEquals(2, m.triangleCount());
        assertEquals("square", m.groups().get(0).name());
    }

    @Test
    void binaryStlWhoseHeaderSaysSolidIsStillBinary() throws IOException {
        Path f = dir.resolve("solid.stl");
        MeshIO.write(head, f);
        byte[] b = Files.readAllBytes(f);
        System.arraycopy("solid head".getBytes(), 0, b, 0, 10);
        Files.write(f, b);
        assertEquals(head.triangleCount(), MeshIO.read(f).triangleCount());
    }

    @Test
    void stlErrorsNameFileAndPlace() throws IOException {
        Path empty = dir.resolve("empty.stl");
        Files.writeString(empty, "solid x\nendsolid x\n");
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(empty));
        assertTrue(e.getMessage().equals(empty + ": no facets"), e.getMessage());
        Path nan = dir.resolve("nan.stl");
        Files.writeString(nan, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\nvertex 0 1 0\n"
                + "endloop\nendfacet\nendsolid\n");
        e = assertThrows(MeshFormatException.class, () -> MeshIO.read(nan));
        assertEquals(5, e.line(), e.getMessage());
        assertTrue(e.problem().contains("not a finite number"), e.getMessage());
    }

    @Test
    void glbRoundTripKeepsVerticesTrianglesUvsAndTexture() throws IOException {
        Path f = dir.resolve("head.glb");
        InterleavedU8 tex = checker();
        MeshIO.writeGlb(head, tex, f);
        MeshReadResult r = MeshIO.readWithWarnings(f);
        Mesh m = r.mesh();
        assertEquals(head.vertexCount(), m.vertexCount(), "vertices after welding");
        for (int v = 0; v < head.vertexCount(); v++) assertEquals(head.x(v), m.x(v), TOL_FLOAT32, "vertex numbering kept");
        assertSameTriangles(head, m, TOL_FLOAT32);
        assertArrayEquals(head.triangles(), m.triangles(), "same vertex indices");
        assertTrue(m.hasTexCoords() && m.hasNormals());
        for (int c = 0; c < head.triangles().length; c++) {
            int a = head.triangleTexCoords()[c], b = m.triangleTexCoords()[c];
            assertEquals(head.texCoords()[2 * a], m.texCoords()[2 * b], TOL_UV);
            assertEquals(head.texCoords()[2 * a + 1], m.texCoords()[2 * b + 1], TOL_UV);
        }
        assertNotNull(r.texture(), "texture kept");
        assertArrayEquals(Rgba.toArgb(tex), Rgba.toArgb(r.texture()));
        assertTrue(r.warnings().isEmpty(), r.warnings().toString());
    }

    @Test
    void contentDecidesNotTheExtension() throws IOException {
        Path glb = dir.resolve("really-glb.obj"), stl = dir.resolve("really-stl.ply");
        MeshIO.writeGlb(head, null, glb);
        MeshIO.write(head, dir.resolve("h.stl"));
        Files.move(dir.resolve("h.stl"), stl);
        assertEquals(MeshIO.Format.GLB, MeshIO.sniff(glb));
        assertEquals(MeshIO.Format.STL, MeshIO.sniff(stl));
        assertEquals(head.triangleCount(), MeshIO.read(glb).triangleCount());
        assertEquals(head.triangleCount(), MeshIO.read(stl).triangleCount());
    }

    @Test
    void gltfJsonWithNodeTransformsAndDataUri() throws IOException {
        // one triangle, instanced twice: translated by (10, 0, 0) and mirrored in x (winding flipped back)
        byte[] bin = new byte[36 + 12];
        ByteBuffer b = ByteBuffer.wrap(bin).order(ByteOrder.LITTLE_ENDIAN);
        b.putFloat(0).putFloat(0).putFloat(0).putFloat(1).putFloat(0).putFloat(0).putFloat(0).putFloat(1).putFloat(0);
        b.putShort((short) 0).putShort((short) 1).putShort((short) 2).putShort((short) 0);
        String uri = "data:application/octet-stream;base64," + Base64.getEncoder().encodeToString(bin);
        String json = String.format(Locale.ROOT, """
                {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
                 "nodes": [{"children": [1, 2], "translation": [10, 0, 0]}, {"mesh": 0}, {"mesh": 0, "scale": [-1, 1, 1]}],
                 "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
                 "buffers": [{"byteLength": %d, "uri": "%s"}],
                 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
                 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                               {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]}
                """, bin.length, uri);
        Path f = dir.resolve("tri.gltf");
        Files.writeString(f, json);
        Mesh m = MeshIO.read(f);
        assertEquals(2, m.triangleCount());
        assertEquals(4, m.vertexCount(), "the two instances share the edge on x = 10 and are welded there");
        assertEquals(10, m.x(m.vertex(0, 0)), 0);
        assertEquals(11, m.x(m.vertex(0, 1)), 0);
        assertEquals(9, m.x(m.vertex(1, 1)) + m.x(m.vertex(1, 2)) - 10, 1e-12, "mirrored instance at x = 10 - x");
        for (int t = 0; t < 2; t++) {
            double ax = m.x(m.vertex(t, 1)) - m.x(m.vertex(t, 0)), ay = m.y(m.vertex(t, 1)) - m.y(m.vertex(t, 0));
            double bx = m.x(m.vertex(t, 2)) - m.x(m.vertex(t, 0)), by = m.y(m.vertex(t, 2)) - m.y(m.vertex(t, 0));
            assertTrue(ax * by - ay * bx > 0, "triangle " + t + " stays counter-clockwise");
        }
    }

    @Test
    void gltfErrorsAreOneLineNamingTheObject() throws IOException {
        Path f = dir.resolve("bad.gltf");
        Files.writeString(f, "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 4}}]}]}");
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(f));
        assertEquals(f + ": mesh 0 primitive 0 POSITION refers to accessors 4 of 0", e.getMessage());
        Files.writeString(f, "{\"asset\": {\"version\": \"2.0\"}}");
        e = assertThrows(MeshFormatException.class, () -> MeshIO.read(f));
        assertTrue(e.getMessage().contains("no triangles"), e.getMessage());
        Files.writeString(f, "{\"asset\": {\"version\": \"2.0\"},\n \"meshes\": [}");
        e = assertThrows(MeshFormatException.class, () -> MeshIO.read(f));
        assertEquals(2, e.line(), e.getMessage());
    }
}
