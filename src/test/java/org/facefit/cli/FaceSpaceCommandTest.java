package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.ReferenceModel;
import org.facefit.fit.ScanLandmarks;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.facefit.mesh.io.MeshIO;
import org.facefit.settings.Settings;
import org.facefit.teach.space.FaceSpaceStage;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code ./facefit facespace …} and {@code ./facefit measure}, run in-process through {@link Main#run}. */
class FaceSpaceCommandTest {
    @TempDir
    Path dir;

    @Test
    void buildInfoSampleMeasure() throws IOException {
        Path fs = dir.resolve("small.fs");
        InfoCommandTest.Run b = InfoCommandTest.run("facespace", "build", "--makehuman", "--count", "12", "--seed", "5", "--out",
                fs.toString());
        assertEquals(0, b.code(), b.err());
        assertTrue(b.out().startsWith("built " + fs + " from 12 faces (seed 5)"), b.out());
        InfoCommandTest.Run info = InfoCommandTest.run("facespace", "info", fs.toString());
        assertEquals(0, info.code(), info.err());
        assertTrue(info.out().contains("vertices:    3260"), info.out());
        assertTrue(info.out().contains("faces:       12"), info.out());
        assertTrue(info.out().contains("global: 3260 vertices"), info.out());
        assertTrue(info.out().contains("anthropometry of the mean face:"), info.out());
        String sep = System.getProperty("line.separator");
        assertTrue(info.out().startsWith("file:        " + fs + sep), info.out());
        Path lesson = dir.resolve("lesson");
        InfoCommandTest.Run t = InfoCommandTest.run("facespace", "teach", fs.toString(), "--out", lesson.toString());
        assertEquals(0, t.code(), t.err());
        for (FaceSpaceStage st : FaceSpaceStage.values()) {
            assertTrue(Files.readString(lesson.resolve(st.fileStem() + ".html")).contains(st.title()), st.name());
            assertTrue(Files.readString(lesson.resolve(st.fileStem() + ".csv")).lines().count() > 1, st.name());
        }
        assertTrue(t.out().contains(lesson.resolve("teach-space-2-population.csv") + "  " + lesson.resolve(
                "teach-space-2-population.html") + " (24 rows)"), t.out());
        Path obj = dir.resolve("face.obj");
        InfoCommandTest.Run s = InfoCommandTest.run("facespace", "sample", fs.toString(), "--seed", "9", "--out", obj.toString());
        assertEquals(0, s.code(), s.err());
        Mesh face = MeshIO.read(obj);
        assertEquals(3260, face.vertexCount());
        Path json = dir.resolve("m.json");
        InfoCommandTest.Run m = InfoCommandTest.run("measure", obj.toString(), "--json", json.toString());
        assertEquals(0, m.code(), m.err());
        assertTrue(m.out().contains("ex-ex (mm)"), m.out());
        JsonNode root = new ObjectMapper().readTree(json.toFile());
        assertEquals("weinberg2016", root.get("source").asText());
        assertEquals(20, root.get("measurements").size());
        assertTrue(root.get("measurements").get(0).get("z").isNumber());
    }

    @Test
    void infoAndSampleWithoutAFileUseTheCachedDefaultSpace() throws IOException {
        System.setProperty(Settings.CACHE_DIR, dir.resolve("cache").toString());
        try {
            InfoCommandTest.Run b = InfoCommandTest.run("facespace", "build", "--makehuman", "--count", "6", "--out",
                    FaceSpaces.defaultFile().toString());
            assertEquals(0, b.code(), b.err());
            InfoCommandTest.Run info = InfoCommandTest.run("facespace", "info");
            assertEquals(0, info.code(), info.err());
            assertTrue(info.out().startsWith("file:        default, " + FaceSpaces.defaultFile()), info.out());
            assertTrue(info.out().contains("faces:       6"), info.out());
            Path obj = dir.resolve("default-sample.obj");
            InfoCommandTest.Run s = InfoCommandTest.run("facespace", "sample", "--out", obj.toString());
            assertEquals(0, s.code(), s.err());
            assertEquals(3260, MeshIO.read(obj).vertexCount());
            InfoCommandTest.Run two = InfoCommandTest.run("facespace", "info", "a.fs", "b.fs");
            assertEquals(2, two.code());
            assertTrue(two.err().contains("info takes at most one face-space file, got 2"), two.err());
        } finally {
            System.clearProperty(Settings.CACHE_DIR);
        }
    }

    @Test
    void buildFromFolderAlignsReportsAndRejects() throws IOException {
        Path scans = Files.createDirectories(dir.resolve("scans"));
        ReferenceModel ref = ReferenceModel.embedded();
        MeshIO.write(ref.mesh(), scans.resolve("a_reference.obj"));
        Mesh big = ref.mesh().copy();
        for (int i = 0; i < big.positions().length; i++) big.positions()[i] *= 1.05;
        MeshIO.write(big, scans.resolve("b_bigger.obj"));
        Mesh moved = Mesh.of(big.positions().clone(), big.triangles());
        for (int v = 0; v < moved.vertexCount(); v++) moved.positions()[3 * v] += 0.5;
        Mesh retri = Subdivision.midpoint(moved, 1);
        MeshIO.write(retri, scans.resolve("c_scan.obj"));
        Map<String, double[]> lm = new LinkedHashMap<>();
        for (Map.Entry<String, Integer> e : ref.landmarks().entrySet()) {
            int v = e.getValue();
            lm.put(e.getKey(), new double[] {moved.x(v), moved.y(v), moved.z(v)});
        }
        ScanLandmarks.write(scans.resolve("c_scan.landmarks.json"), lm);
        Files.writeString(scans.resolve("d_small.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        Files.writeString(scans.resolve("e_nan.obj"), Files.readString(scans.resolve("a_reference.obj")).replaceFirst("v [^\\n]*",
                "v nan 0 0"));
        Path fs = dir.resolve("from.fs");
        InfoCommandTest.Run r = InfoCommandTest.run("facespace", "build", "--from", scans.toString(), "--out", fs.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains(scans.resolve("c_scan.obj") + ": aligned on 38 landmarks"), r.out());
        assertTrue(r.out().contains("rejected " + scans.resolve("d_small.obj")
                + ": has 3 vertices, the reference 3260, and no landmark file d_small.landmarks.json"),
                r.out());
        assertTrue(r.out().contains("rejected " + scans.resolve("e_nan.obj")), r.out());
        assertTrue(r.out().contains("from 3 faces (2 rejected)"), r.out());
        Path empty = Files.createDirectories(dir.resolve("empty"));
        r = InfoCommandTest.run("facespace", "build", "--from", empty.toString(), "--out", fs.toString());
        assertEquals(1, r.code());
        assertEquals("facefit facespace: " + empty + ": no OBJ or PLY files\n", r.err());
    }

    @Test
    void badInputGivesOneLineNamingTheFile() throws IOException {
        Path junk = dir.resolve("junk.fs");
        Files.writeString(junk, "hello");
        InfoCommandTest.Run r = InfoCommandTest.run("facespace", "info", junk.toString());
        assertEquals(1, r.code());
        assertEquals("facefit facespace: " + junk + ": at byte 0: file ends while reading the magic number (8 bytes needed, 5 left)\n",
                r.err());
        Path missing = dir.resolve("none.fs");
        r = InfoCommandTest.run("facespace", "sample", missing.toString(), "--out", dir.resolve("x.obj").toString());
        assertEquals(1, r.code());
        assertEquals("facefit facespace: " + missing + ": no such file\n", r.err());
        Path tetra = dir.resolve("t.obj");
        Files.writeString(tetra, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n");
        r = InfoCommandTest.run("measure", tetra.toString());
        assertEquals(1, r.code());
        assertEquals("facefit measure: " + tetra
                + ": has 4 vertices, the reference topology 3260 (give --landmarks for other meshes)\n", r.err());
        Path lm = dir.resolve("lm.json");
        Files.writeString(lm, "{\"ex_r\": 0, \"ex_l\": 7}");
        r = InfoCommandTest.run("measure", tetra.toString(), "--landmarks", lm.toString());
        assertEquals(1, r.code());
        assertEquals("facefit measure: " + tetra + ": landmark ex_l is vertex 7, but the mesh has 4 vertices\n", r.err());
        Files.writeString(lm, "{\"ex_r\": 0, \"ex_l\": 1}");
        r = InfoCommandTest.run("measure", tetra.toString(), "--landmarks", lm.toString(), "--mm-per-unit", "10");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("(no landmark en_r)"), r.out());
        r = InfoCommandTest.run("facespace", "build", "--out", dir.resolve("y.fs").toString());
        assertEquals(2, r.code());
        assertEquals("facefit facespace: build needs one population source: --makehuman or --from DIR\n", r.err());
    }
}
