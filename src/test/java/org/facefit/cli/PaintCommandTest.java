package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.facefit.image.io.ImageFiles;
import org.facefit.paint.job.PaintExamples;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code ./facefit paint} end to end on a small generated example; bad input gives one line. */
class PaintCommandTest {
    @TempDir
    static Path dir;
    private static Path photo;

    @BeforeAll
    static void photo() throws IOException {
        photo = dir.resolve("example.png");
        ImageFiles.writePng(PaintExamples.photo(3), photo);
    }

    private static InfoCommandTest.Run paint(String out, String... extra) {
        String[] base = {"paint", "--example", photo.toString(), "--size", "128", "--portrait", "96", "--no-render", "--out",
                dir.resolve(out).toString()};
        return InfoCommandTest.run(Stream.concat(Stream.of(base), Stream.of(extra)).toArray(String[]::new));
    }

    @Test
    void theSameSeedGivesTheSameFiles() throws IOException {
        InfoCommandTest.Run a = paint("a", "--seed", "7", "--teach", dir.resolve("teach").toString());
        assertEquals(0, a.code(), a.err());
        assertTrue(a.out().contains("10 components"), a.out());
        InfoCommandTest.Run b = paint("b", "--seed", "7");
        assertEquals(0, b.code(), b.err());
        for (String f : new String[] {"texture.png", "b-prime.png", "face.obj", "face.mtl", "face.glb", "mask-photo-nose.png",
                "mask-face-chin.png"}) {
            assertArrayEquals(Files.readAllBytes(dir.resolve("a").resolve(f)), Files.readAllBytes(dir.resolve("b").resolve(f)), f);
        }
        JsonNode s = new ObjectMapper().readTree(dir.resolve("a").resolve("summary.json").toFile());
        assertEquals(10, s.get("components").size());
        assertEquals(7, s.get("seed").asLong());
        assertEquals(128, s.get("textureSize").asInt());
        for (JsonNode c : s.get("components")) {
            assertTrue(c.get("ms").asDouble() > 0, c.toString());
            assertTrue(c.get("targetPixels").asInt() > 0, c.toString());
        }
        try (Stream<Path> files = Files.list(dir.resolve("teach"))) {
            assertEquals(51, files.filter(p -> p.toString().endsWith(".png")).count());
        }
        assertEquals(128, ImageFiles.read(dir.resolve("a").resolve("texture.png")).width);
    }

    @Test
    void aCraftedFacePaints() throws IOException {
        Path script = dir.resolve("pulls.json");
        Files.writeString(script, """
                {"format": "facefit-craft-script", "version": 1, "mode": "global",
                 "pulls": [{"curve": "NOSE", "point": 9, "move_mm": [0, -2, 4]}]}
                """);
        InfoCommandTest.Run c = InfoCommandTest.run("craft", "--script", script.toString(), "--no-render", "--out",
                dir.resolve("crafted").toString());
        assertEquals(0, c.code(), c.err());
        InfoCommandTest.Run r = paint("c", "--craft", dir.resolve("crafted").toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(Files.exists(dir.resolve("c").resolve("texture.png")));
    }

    @Test
    void badInputIsOneLineNamingTheFile() throws IOException {
        Path noFace = dir.resolve("noise.png");
        ImageFiles.writePng(PaintExamples.noFace(1), noFace);
        Path cube = dir.resolve("tri.obj");
        Files.writeString(cube, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        String out = dir.resolve("bad").toString();
        Object[][] cases = {
            {new String[] {"paint", "--example", noFace.toString(), "--out", out}, 3, noFace + ": no face found"},
            {new String[] {"paint", "--example", dir.resolve("missing.png").toString(), "--out", out}, 2,
                dir.resolve("missing.png") + ": no such file"},
            {new String[] {"paint", "--face", cube.toString(), "--out", out}, 2, cube + ": 3 vertices, 1 triangles is not the reference"},
            {new String[] {"paint", "--craft", dir.resolve("nowhere").toString(), "--out", out}, 2,
                dir.resolve("nowhere") + ": not a folder"},
            {new String[] {"paint", "--out", out, "--out", out}, 2, "option --out is given twice"},
            {new String[] {"paint", "--face", cube.toString(), "--craft", dir.toString(), "--out", out}, 2, "--face and --craft exclude"},
            {new String[] {"paint", "--size", "12", "--out", out}, 2, "--size must be between 64 and 4096, got 12"},
            {new String[] {"paint", "--example", photo.toString()}, 2, "option --out is required"},
        };
        for (Object[] c : cases) {
            InfoCommandTest.Run r = InfoCommandTest.run((String[]) c[0]);
            assertEquals(c[1], r.code(), r.err());
            assertEquals(1, r.err().lines().count(), r.err());
            assertTrue(r.err().startsWith("facefit paint: ") && r.err().contains((String) c[2]), r.err());
        }
        assertFalse(Files.exists(dir.resolve("bad")), "no output folder after a failure");
    }
}
