package org.facefit.mesh.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The rule of docs/mesh-formats.md on files written by real exporters: what FaceFit does not need
 * (normals, texture coordinates, materials, free header text, the text encoding) gives a warning
 * naming file and line and the geometry loads; what it needs stays an error.
 */
class MeshLeniencyTest {
    static final String QUAD = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\n";

    @TempDir
    Path dir;

    private Path write(String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, text, StandardCharsets.UTF_8);
        return p;
    }

    private static boolean has(MeshReadResult r, String fragment) {
        return r.warnings().stream().anyMatch(w -> w.contains(fragment));
    }

    @Test
    void blenderPlyHeaderWithoutCommentKeywordLoadsWithAWarning() throws IOException {
        Path p = write("blender.ply", "ply\nformat ascii 1.0\nCreated by Blender3D 247 - www.blender3d.org, source file: 'head.blend'\n"
                + "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                + "element face 1\nproperty list uchar uint vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
        MeshReadResult r = MeshIO.readWithWarnings(p);
        assertEquals(1, r.mesh().triangleCount());
        assertTrue(has(r, p + ", line 3: unknown header line 'Created by Blender3D 247"), r.warnings().toString());
    }

    @Test
    void plyWithoutFormatStaysAnError() throws IOException {
        Path p = write("noformat.ply", "ply\nCreated by something\nelement vertex 0\nend_header\n");
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(p));
        assertTrue(e.problem().contains("no 'format' line"), e.getMessage());
    }

    @Test
    void normalIndicesWithoutNormalsDropTheNormals() throws IOException {
        Path p = write("dangling.obj", QUAD + "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/1/1\n");
        MeshReadResult r = MeshIO.readWithWarnings(p);
        assertEquals(2, r.mesh().triangleCount());
        assertFalse(r.mesh().hasNormals());
        assertTrue(r.mesh().hasTexCoords(), "texture coordinates are valid and kept");
        assertTrue(has(r, p + ", line 8: normal index 1 is out of range (0 defined so far) (6 corners in all); normals dropped"),
                r.warnings().toString());
    }

    @Test
    void danglingTextureIndexDropsTheTextureCoordinates() throws IOException {
        Path p = MeshCorpusTest.resource("bad/vt_out_of_range.obj");
        MeshReadResult r = MeshIO.readWithWarnings(p);
        assertEquals(1, r.mesh().triangleCount());
        assertFalse(r.mesh().hasTexCoords());
        assertTrue(has(r, p + ", line 5: texture coordinate index 2 is out of range (1 defined so far)"), r.warnings().toString());
    }

    @Test
    void vertexIndexOutOfRangeStaysAnError() throws IOException {
        Path p = write("bad.obj", QUAD + "f 1 2 5\n");
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(p));
        assertEquals(8, e.line());
        assertTrue(e.problem().contains("vertex index 5 is out of range"), e.getMessage());
    }

    @Test
    void unnamedMaterialIsSkippedWithAWarning() throws IOException {
        write("m.mtl", "newmtl\nKd 1 0 0\nmap_Kd nothing.png\nnewmtl skin\nKd 0.8 0.6 0.5\n");
        Path p = write("unnamed.obj", "mtllib m.mtl\nusemtl skin\n" + QUAD + "f 1 2 3\n");
        MeshReadResult r = MeshIO.readWithWarnings(p);
        assertEquals(1, r.mesh().triangleCount());
        assertEquals(1, r.mesh().materials().size());
        assertEquals(0.8, r.mesh().materials().get(0).diffuseColor()[0]);
        assertTrue(has(r, dir.resolve("m.mtl") + ", line 1: 'newmtl' without a name"), r.warnings().toString());
    }

    @Test
    void brokenMaterialLibraryIsSkippedWithAWarning() throws IOException {
        write("broken.mtl", "newmtl skin\nKd red green blue\n");
        Path p = write("broken.obj", "mtllib broken.mtl\nusemtl skin\n" + QUAD + "f 1 2 3\n");
        MeshReadResult r = MeshIO.readWithWarnings(p);
        assertEquals(1, r.mesh().triangleCount());
        assertTrue(has(r, dir.resolve("broken.mtl") + ", line 2: 'Kd' value is not a finite number: 'red';"
                + " material library 'broken.mtl' skipped"),
                r.warnings().toString());
    }

    @Test
    void utf16WithByteOrderMarkIsDecoded() throws IOException {
        String text = "# tête\n" + QUAD + "f 1/1 2/2 3/3\nf 1/1 3/3 4/1\n";
        for (Charset cs : new Charset[] {StandardCharsets.UTF_16LE, StandardCharsets.UTF_16BE}) {
            Path p = dir.resolve("utf16-" + cs.name() + ".obj");
            byte[] bom = cs == StandardCharsets.UTF_16LE ? new byte[] {(byte) 0xFF, (byte) 0xFE} : new byte[] {(byte) 0xFE, (byte) 0xFF};
            byte[] body = text.getBytes(cs);
            byte[] all = new byte[bom.length + body.length];
            System.arraycopy(bom, 0, all, 0, 2);
            System.arraycopy(body, 0, all, 2, body.length);
            Files.write(p, all);
            MeshReadResult r = MeshIO.readWithWarnings(p);
            Mesh m = r.mesh();
            assertEquals(4, m.vertexCount(), cs.name());
            assertEquals(2, m.triangleCount(), cs.name());
            assertTrue(has(r, p + ", line 1: UTF-16 text (" + cs.name()), r.warnings().toString());
        }
    }

    @Test
    void utf8ByteOrderMarkIsAWarning() throws IOException {
        Path p = write("bom.obj", "\uFEFF" + QUAD + "f 1 2 3\n");
        MeshReadResult r = MeshIO.readWithWarnings(p);
        assertEquals(1, r.mesh().triangleCount());
        assertTrue(has(r, p + ", line 1: UTF-8 byte order mark skipped"), r.warnings().toString());
    }

    @Test
    void objWithOnlyMaterialStatementsIsAnError() throws IOException {
        write("only.mtl", "newmtl skin\n");
        Path p = write("only.obj", "mtllib only.mtl\nusemtl skin\n");
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(p));
        assertTrue(e.getMessage().startsWith(p + ": no geometry"), e.getMessage());
    }

    @Test
    void emptyPlyIsAnError() throws IOException {
        Path p = write("empty.ply", "ply\nformat ascii 1.0\nelement vertex 0\n"
                + "property float x\nproperty float y\nproperty float z\nend_header\n");
        MeshFormatException e = assertThrows(MeshFormatException.class, () -> MeshIO.read(p));
        assertTrue(e.problem().contains("no geometry"), e.getMessage());
    }
}
