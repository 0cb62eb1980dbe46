package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.io.MeshIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code ./facefit info} on STL and glTF, and the warnings and errors of docs/mesh-formats.md. */
class InfoMeshFormatsTest {
    @TempDir
    Path dir;

    @Test
    void stlAndGlbOfTheHeadShowItsVerticesAndBoundaryLoops() throws IOException {
        InfoCommandTest.Run obj = InfoCommandTest.run("info", objOfHead().toString());
        String loops = line(obj.out(), "boundary loops:");
        for (String name : new String[] {"head.stl", "head.glb"}) {
            Path f = dir.resolve(name);
            MeshIO.write(EmbeddedData.genericHead(), f);
            InfoCommandTest.Run r = InfoCommandTest.run("info", f.toString());
            assertTrue(r.out().contains("vertices:    3260"), r.out());
            assertTrue(r.out().contains("triangles:   6388"), r.out());
            assertEquals(loops, line(r.out(), "boundary loops:"), name);
            assertTrue(r.out().contains("warnings:    none"), r.out());
            assertEquals(obj.code(), r.code(), name + ": the same problems as the OBJ");
        }
    }

    @Test
    void warningsAreCountedOneALine() throws IOException {
        Path f = dir.resolve("dangling.obj");
        Files.writeString(f, "\uFEFFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n");
        InfoCommandTest.Run r = InfoCommandTest.run("info", f.toString());
        assertEquals(0, r.code(), r.out() + r.err());
        assertTrue(r.out().contains("warnings:    2\n"), r.out());
        assertTrue(r.out().contains("  warning: " + f + ", line 1: UTF-8 byte order mark skipped\n"), r.out());
        assertTrue(r.out().contains("  warning: " + f + ", line 4: normal index 1 is out of range"), r.out());
    }

    @Test
    void noGeometryIsOneLineError() throws IOException {
        Path f = dir.resolve("materials-only.obj");
        Files.writeString(f, "mtllib none.mtl\nusemtl skin\n");
        InfoCommandTest.Run r = InfoCommandTest.run("info", f.toString());
        assertEquals(1, r.code());
        assertEquals(f + ": no geometry: no 'v' and no 'f' statement", r.err().strip().replaceFirst("^facefit info: ", ""));
        assertEquals("", r.out());
    }

    private Path objOfHead() throws IOException {
        Path f = dir.resolve("head.obj");
        MeshIO.write(EmbeddedData.genericHead(), f);
        return f;
    }

    private static String line(String out, String start) {
        return out.lines().filter(l -> l.startsWith(start)).findFirst().orElse("");
    }
}
