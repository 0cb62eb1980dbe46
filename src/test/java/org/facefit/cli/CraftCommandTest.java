package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code ./facefit craft}: deterministic output, and one clear line for each kind of bad script. */
class CraftCommandTest {
    static final String SCRIPT = """
            {"format": "facefit-craft-script", "version": 1, "mode": "global",
             "pulls": [
              {"curve": "NOSE", "point": 9, "move_mm": [0, -2, 4]},
              {"curve": "LOWER_LIP", "point": 16, "move_mm": [0, -3, 1], "mode": "working-region"},
              {"vertex": 1120, "move_mm": [0, -4, 2], "mode": "regional"}
             ]}
            """;

    @TempDir
    Path dir;

    private Path write(String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, text);
        return p;
    }

    @Test
    void theSameScriptGivesTheSameFilesTwice() throws IOException {
        Path s = write("pulls.json", SCRIPT);
        for (String out : new String[] {"a", "b"}) {
            InfoCommandTest.Run r = InfoCommandTest.run("craft", "--script", s.toString(), "--no-render", "--target-sample", "11", "--out",
                    dir.resolve(out).toString());
            assertEquals(0, r.code(), r.err());
            assertTrue(r.out().contains("applied 3 pulls"), r.out());
        }
        for (String f : new String[] {"face.obj", "face.glb", "measurements.json"}) {
            assertArrayEquals(Files.readAllBytes(dir.resolve("a").resolve(f)), Files.readAllBytes(dir.resolve("b").resolve(f)), f);
        }
        Mesh face = MeshIO.read(dir.resolve("a").resolve("face.obj"));
        assertEquals(3260, face.vertexCount());
        JsonNode craft = new ObjectMapper().readTree(dir.resolve("a").resolve("craft.json").toFile());
        assertEquals(3, craft.get("pulls").size());
        assertEquals("working-region", craft.get("pulls").get(1).get("mode").asText());
        assertTrue(craft.get("pulls").get(0).get("movedMm").asDouble() > 0);
        assertTrue(craft.get("target").get("meanDistanceAfterMm").isNumber());
        JsonNode m = new ObjectMapper().readTree(dir.resolve("a").resolve("measurements.json").toFile());
        assertTrue(m.get("after").get("proportions").size() > 10);
    }

    @Test
    void teachExportsTheFirstPullsStages() throws IOException {
        Path s = write("pulls.json", SCRIPT);
        Path teach = dir.resolve("teach");
        InfoCommandTest.Run r = InfoCommandTest.run("craft", "--script", s.toString(), "--no-render", "--teach", teach.toString(), "--out",
                dir.resolve("o").toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(Files.readAllLines(teach.resolve("teach-craft-1-roi.csv")).size() > 100);
        assertTrue(Files.readAllLines(teach.resolve("teach-craft-2-soi.csv")).size() > 5);
        assertTrue(Files.readAllLines(teach.resolve("teach-craft-3-fae.csv")).size() > 2, "the nose outline carries landmarks");
        java.util.List<String> modes = Files.readAllLines(teach.resolve("teach-craft-4-modes.csv"));
        assertEquals(5, modes.size(), modes.toString());
        assertTrue(modes.get(4).startsWith("global,"), modes.toString());
    }

    @Test
    void badScriptsGiveOneLineWithTheirPosition() throws IOException {
        String[][] cases = {
            {"{\"format\": \"facefit-craft-script\", \"version\": 1, \"pulls\": [\n"
                + "  {\"curve\": \"NOSEY\", \"point\": 1, \"move_mm\": [0, 0, 1]}]}",
                ":2:3: pull 1: unknown curve \"NOSEY\""},
            {"{\"format\": \"facefit-craft-script\", \"version\": 1, \"pulls\": [\n {\"vertex\": 1, \"move_mm\": [0, 0, 1]},\n"
                    + "  {\"vertex\": 1, \"move_mm\": [0, NaN, 1]}]}", ":3:3: pull 2: move_mm[1] is NaN, not a finite number"},
            {"{\"format\": \"facefit-craft-script\", \"version\": 1, \"pulls\": [{\"vertex\": 99999, \"move_mm\": [0, 0, 1]}]}",
                ":1:60: pull 1: vertex 99999 is out of range (the face has vertices 0..3259)"},
            {"{\"format\": \"facefit-craft-script\", \"version\": 1, \"pulls\": "
                + "[{\"curve\": \"NOSE\", \"point\": 40, \"move_mm\": [0, 0, 1]}]}",
                ": pull 1: curve NOSE has points 0..18, \"point\" is 40"},
            {"{\"format\": \"facefit-craft-script\", \"version\": 1, \"pulls\": [\n{\"vertex\": 1, \"move_mm\": [0, 0, 1]]}",
                ":2:35: not valid JSON: Unexpected close marker"},
            {"{\"format\": \"facefit-craft-script\", \"version\": 1, \"mode\": \"sideways\", \"pulls\": []}", "unknown mode 'sideways'"},
        };
        int k = 0;
        for (String[] c : cases) {
            Path s = write("bad" + k++ + ".json", c[0]);
            InfoCommandTest.Run r = InfoCommandTest.run("craft", "--script", s.toString(), "--no-render", "--out",
                    dir.resolve("o").toString());
            assertEquals(1, r.code(), c[0]);
            String line = r.err().strip();
            assertEquals(1, line.lines().count(), line);
            assertTrue(line.contains(s.toString()) && line.contains(c[1]), "expected '" + c[1] + "' in: " + line);
        }
        assertTrue(!Files.exists(dir.resolve("o").resolve("face.obj")), "nothing written for a bad script");
    }
}
