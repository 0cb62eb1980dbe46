package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code ./facefit info}, run in-process through {@link Main#run}. */
class InfoCommandTest {
    @TempDir
    Path dir;

    record Run(int code, String out, String err) {
    }

    static Run run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int code = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    private Path write(String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, text);
        return p;
    }

    private static final String TETRA = """
            v 1 1 1
            v -1 -1 1
            v -1 1 -1
            v 1 -1 -1
            f 1 2 4
            f 1 4 3
            f 1 3 2
            f 2 3 4
            """;

    @Test
    void cleanTetrahedronExitsZero() throws IOException {
        Run r = run("info", write("tetra.obj", TETRA).toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("vertices:    4"), r.out());
        assertTrue(r.out().contains("triangles:   4"), r.out());
        assertTrue(r.out().contains("boundary loops: 0"), r.out());
        assertTrue(r.out().contains("components:  1"), r.out());
        assertTrue(r.out().contains("problems:    none"), r.out());
        assertEquals("", r.err());
    }

    @Test
    void duplicateFacesAndUnusedVertexExitThree() throws IOException {
        Run r = run("info", write("dup.obj", TETRA + "v 9 9 9\nf 4 2 1\n").toString());
        assertEquals(InfoCommand.EXIT_PROBLEMS, r.code(), r.out());
        assertTrue(r.out().contains("1 duplicate triangle (same vertices as an earlier one): triangle 4"), r.out());
        assertTrue(r.out().contains("1 unreferenced vertex: vertex 4"), r.out());
        assertTrue(r.out().contains("non-manifold edges"), "the duplicate puts three triangles on its edges: " + r.out());
    }

    @Test
    void embeddedHeadIsDescribedAndClean() throws IOException {
        Path head = dir.resolve("head.obj");
        try (InputStream in = EmbeddedData.open(EmbeddedData.HEAD_OBJ)) {
            Files.copy(in, head);
        }
        Run r = run("info", head.toString());
        assertEquals(0, r.code(), r.out());
        assertTrue(r.out().contains("vertices:    3260"), r.out());
        assertTrue(r.out().contains("triangles:   6388"), r.out());
        assertTrue(r.out().contains("boundary loops: 4 (vertices: "), r.out());
        assertTrue(r.out().contains("uvs:"), r.out());
        assertTrue(r.out().contains("diagonal"), r.out());
    }

    @Test
    void plyFilesAreReadToo() throws IOException {
        String ply = """
                ply
                format ascii 1.0
                element vertex 4
                property float x
                property float y
                property float z
                element face 4
                property list uchar int vertex_indices
                end_header
                1 1 1
                -1 -1 1
                -1 1 -1
                1 -1 -1
                3 0 1 3
                3 0 3 2
                3 0 2 1
                3 1 2 3
                """;
        Run r = run("info", write("tetra.ply", ply).toString());
        assertEquals(0, r.code(), r.err() + r.out());
        assertTrue(r.out().contains("triangles:   4"), r.out());
        Run open = run("info", write("open.ply", ply.replace("element face 4", "element face 3").replace("3 1 2 3\n", "")).toString());
        assertEquals(0, open.code(), "an open surface is not a problem: " + open.out());
        assertTrue(open.out().contains("boundary loops: 1 (vertices: 3)"), open.out());
    }

    @Test
    void badFileGivesOneLineWithFileAndLine() throws IOException {
        Path bad = write("bad.obj", "v 0 0 0\nv 1 0\n");
        Run r = run("info", bad.toString());
        assertEquals(1, r.code());
        assertEquals(1, r.err().lines().count(), r.err());
        assertTrue(r.err().startsWith("facefit info: " + bad + ", line 2: "), r.err());
        assertEquals("", r.out());
    }

    @Test
    void missingFileAndBadArguments() {
        Run r = run("info", dir.resolve("nothing.obj").toString());
        assertEquals(1, r.code());
        assertEquals("facefit info: " + dir.resolve("nothing.obj") + ": no such file", r.err().strip());
        Run none = run("info");
        assertEquals(2, none.code());
        assertEquals(1, none.err().lines().count());
        Run opt = run("info", "--bogus", "x.obj");
        assertEquals(2, opt.code());
        assertTrue(opt.err().contains("unknown option --bogus"), opt.err());
    }

    @Test
    void helpDocumentsTheExitCodes() {
        Run r = run("info", "--help");
        assertEquals(0, r.code());
        assertTrue(r.out().contains("3 problems found"), r.out());
        assertTrue(run("--help").out().contains("info"));
    }
}
