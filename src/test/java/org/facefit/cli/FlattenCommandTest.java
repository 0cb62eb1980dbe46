package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.mesh.io.ObjWriter;
import org.facefit.param.MeshRegion;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code ./facefit flatten}, run in-process through {@link Main#run}. */
class FlattenCommandTest {
    /** Distance of a pinned UV from the circle of radius 1/2 (round-off of cos/sin and the OBJ text). */
    static final double TOL_CIRCLE = 1e-9;

    @TempDir
    Path dir;

    private Path head() throws IOException {
        Path f = dir.resolve("head.obj");
        Mesh m = EmbeddedData.genericHead();
        ObjWriter.write(Mesh.of(m.positions(), m.triangles()), f);
        return f;
    }

    @Test
    void flattensTheHeadOntoTheDiskWithStageTimings() throws IOException {
        Path out = dir.resolve("uv.obj"), metrics = dir.resolve("m.json");
        InfoCommandTest.Run r = InfoCommandTest.run("flatten", head().toString(), "--out", out.toString(), "--metrics", metrics.toString(),
                "--untangle");
        assertEquals(0, r.code(), r.err());
        JsonNode m = new ObjectMapper().readTree(metrics.toFile());
        for (String k : new String[] {"weightsMs", "orderingMs", "factorMs", "solveMs", "untangleMs", "flips", "stretchL2"}) {
            assertTrue(m.has(k) && m.get(k).isNumber(), k + " missing in " + m);
            assertTrue(m.get(k).asDouble() >= 0, k + " negative");
        }
        assertEquals(0, m.get("flips").asInt(), "untangled map has flips");
        assertTrue(m.get("foldFree").asBoolean());
        Mesh read = MeshIO.readWithWarnings(out).mesh();
        Mesh orig = EmbeddedData.genericHead();
        assertEquals(orig.vertexCount(), read.vertexCount());
        assertTrue(read.hasTexCoords());
        // the longest loop (the neck) lies on the circle; every UV inside the disk
        int[] neck = MeshRegion.all(orig).outerLoop(orig.positions());
        double[] uv = perVertex(read);
        for (int v : neck) assertEquals(0.5, Math.hypot(uv[2 * v] - 0.5, uv[2 * v + 1] - 0.5), TOL_CIRCLE, "pinned vertex " + v);
        for (int v = 0; v < read.vertexCount(); v++) {
            assertTrue(Math.hypot(uv[2 * v] - 0.5, uv[2 * v + 1] - 0.5) <= 0.5 + TOL_CIRCLE, "vertex " + v + " outside the disk");
        }
    }

    private static double[] perVertex(Mesh m) {
        double[] uv = new double[2 * m.vertexCount()];
        int[] tri = m.triangles(), tt = m.triangleTexCoords();
        double[] tc = m.texCoords();
        for (int c = 0; c < tri.length; c++) {
            uv[2 * tri[c]] = tc[2 * tt[c]];
            uv[2 * tri[c] + 1] = tc[2 * tt[c] + 1];
        }
        return uv;
    }

    @Test
    void everyWeightKindRuns() throws IOException {
        Path h = head();
        for (String w : new String[] {"uniform", "shape-preserving", "mean-value"}) {
            InfoCommandTest.Run r = InfoCommandTest.run("flatten", h.toString(), "--weights", w, "--boundary", "0", "--out",
                    dir.resolve(w + ".obj").toString());
            assertEquals(0, r.code(), w + ": " + r.err());
            assertTrue(Files.size(dir.resolve(w + ".obj")) > 0);
        }
    }

    @Test
    void theMultigridSolverMatchesTheDirectOne() throws IOException {
        Path h = head();
        JsonNode[] m = new JsonNode[2];
        double[][] uv = new double[2][];
        String[] solvers = {"direct", "multigrid"};
        for (int k = 0; k < 2; k++) {
            Path out = dir.resolve(solvers[k] + ".obj"), metrics = dir.resolve(solvers[k] + ".json");
            InfoCommandTest.Run r = InfoCommandTest.run("flatten", h.toString(), "--solver", solvers[k], "--out", out.toString(),
                    "--metrics", metrics.toString());
            assertEquals(0, r.code(), r.err());
            m[k] = new ObjectMapper().readTree(metrics.toFile());
            uv[k] = perVertex(MeshIO.readWithWarnings(out).mesh());
            assertEquals(solvers[k], m[k].get("solver").asText());
        }
        assertEquals(0, m[1].get("orderingMs").asDouble());
        assertTrue(m[1].get("iterations").asInt() > 0);
        assertTrue(m[1].get("relativeResidual").asDouble() <= 1e-10, m[1].toString());
        assertEquals(m[0].get("flips").asInt(), m[1].get("flips").asInt());
        // the OBJ prints the UVs to about 1e-9 relative: they agree to that
        for (int i = 0; i < uv[0].length; i++) assertEquals(uv[0][i], uv[1][i], TOL_CIRCLE, "uv entry " + i);
        InfoCommandTest.Run bad = InfoCommandTest.run("flatten", h.toString(), "--solver", "cg", "--out", dir.resolve("x.obj").toString());
        assertEquals(2, bad.code());
        assertTrue(bad.err().contains("--solver"), bad.err());
    }

    @Test
    void closedMeshFailsWithOneLine() throws IOException {
        Path f = dir.resolve("tetra.obj");
        Files.writeString(f, "v 1 1 1\nv -1 -1 1\nv -1 1 -1\nv 1 -1 -1\nf 1 2 4\nf 1 4 3\nf 1 3 2\nf 2 3 4\n");
        Path out = dir.resolve("never.obj");
        InfoCommandTest.Run r = InfoCommandTest.run("flatten", f.toString(), "--out", out.toString());
        assertEquals(1, r.code());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertTrue(r.err().contains("tetra.obj") && r.err().contains("closed"), r.err());
        assertTrue(!Files.exists(out), "no output on failure");
    }

    @Test
    void badArgumentsExitTwo() throws IOException {
        Path h = head(), out = dir.resolve("x.obj");
        InfoCommandTest.Run w = InfoCommandTest.run("flatten", h.toString(), "--weights", "cotan", "--out", out.toString());
        assertEquals(2, w.code());
        assertTrue(w.err().contains("--weights"), w.err());
        InfoCommandTest.Run b = InfoCommandTest.run("flatten", h.toString(), "--boundary", "99", "--out", out.toString());
        assertEquals(2, b.code());
        assertTrue(b.err().contains("boundary loops"), b.err());
        InfoCommandTest.Run o = InfoCommandTest.run("flatten", h.toString());
        assertEquals(2, o.code());
        assertTrue(o.err().contains("--out"), o.err());
        InfoCommandTest.Run missing = InfoCommandTest.run("flatten", dir.resolve("none.obj").toString(), "--out", out.toString());
        assertEquals(1, missing.code());
        assertTrue(missing.err().contains("no such file"), missing.err());
    }
}
