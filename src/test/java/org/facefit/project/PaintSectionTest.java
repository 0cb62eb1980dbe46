package org.facefit.project;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Random;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The project file's {@code paint} section (format version 5) and the reading of a version 4 file, which has none. */
class PaintSectionTest {
    static final String V4 = "/org/facefit/project/v4/crafted.facefit.json";
    @TempDir
    Path dir;

    /** A painting of a two-triangle face with a noisy 48 × 32 texture (every byte value occurs). */
    static ProjectPainting painting() throws IOException {
        InterleavedU8 img = new InterleavedU8(48, 32, 4);
        Random r = new Random(7);
        for (int i = 0; i < img.data.length; i++) img.data[i] = (byte) (i % 4 == 3 ? 255 : r.nextInt(256));
        Map<String, Object> opts = new LinkedHashMap<>();
        opts.put("textureSize", 48L);
        opts.put("seed", -3L);
        opts.put("kappa", 0.5);
        opts.put("remapLuminance", true);
        opts.put("colour", "COPY_EXAMPLE");
        double[] pos = {0, 0, 0, 1.0 / 3, 0, 0, 0, Math.PI, 0, 1e-17, 1, 0};
        double[] uv = {0.1, 0.2, 0.9, 0.2, 0.1, 0.8, 1.0 / 7, 0.8};
        return new ProjectPainting("photos/a.png", "crafted face", "test painting", opts, pos, uv, new int[] {0, 1, 2, 1, 3, 2},
                ImageFiles.pngBytes(img));
    }

    @Test
    void aPaintingRoundTripsByteForByte() throws IOException {
        Project p = Project.defaultProject();
        ProjectPainting a = painting();
        p.setPainting(a);
        Path f = dir.resolve("p.facefit.json");
        ProjectIO.write(p, f);
        assertTrue(Files.readString(f).contains("\"version\" : " + ProjectIO.VERSION));
        ProjectPainting b = ProjectIO.read(f).painting().orElseThrow();
        assertEquals(a, b);
        assertArrayEquals(a.png(), b.png());
        assertEquals(a.options(), b.options());
        Path g = dir.resolve("q.facefit.json");
        ProjectIO.write(ProjectIO.read(f), g);
        assertArrayEquals(Files.readAllBytes(f), Files.readAllBytes(g), "read and written again: the same bytes");
        byte[] tree = new com.fasterxml.jackson.databind.ObjectMapper().enable(
                com.fasterxml.jackson.databind.SerializationFeature.INDENT_OUTPUT).writeValueAsBytes(ProjectIO.toJson(p));
        byte[] withNewline = java.util.Arrays.copyOf(tree, tree.length + 1);
        withNewline[tree.length] = '\n';
        assertArrayEquals(withNewline, Files.readAllBytes(f), "the joined painting section is what the whole tree prints");
    }

    @Test
    void aVersion4FileReadsWithItsCraftAndNoPainting() throws IOException {
        Project p;
        try (InputStream in = PaintSectionTest.class.getResourceAsStream(V4)) {
            p = ProjectIO.read(in, "crafted.facefit.json", dir);
        }
        assertFalse(p.painting().isPresent());
        assertArrayEquals(new double[] {0.1, -0.2, 0.30000000000000004, 1.0E-7, 2.5, -3.75}, p.craft().orElseThrow().positions());
        assertEquals(1, p.craft().orElseThrow().gestures().size());
        assertEquals(3, p.correspondences().size());
        assertEquals("photos/anna.png", p.textureSource());
        Path f = dir.resolve("up.facefit.json");
        ProjectIO.write(p, f);
        String s = Files.readString(f);
        assertTrue(s.contains("\"version\" : 5"), "saved as the current version");
        assertFalse(s.contains("\"paint\""));
        assertArrayEquals(p.craft().orElseThrow().positions(), ProjectIO.read(f).craft().orElseThrow().positions());
    }

    @Test
    void aDamagedSectionIsOneLineNamingItsPath() throws IOException {
        Project p = Project.empty();
        p.setPainting(painting());
        Path f = dir.resolve("p.facefit.json");
        ProjectIO.write(p, f);
        String good = Files.readString(f);
        String sha = PaintingIO.sha256(painting().png());
        assertProblem(good.replace(sha, "0" + sha.substring(1)), "$.paint.texture.data: SHA-256 of the");
        assertProblem(good.replace("\"version\" : 5", "\"version\" : 4"), "$.paint: a paint section needs format version 5");
        assertProblem(good.replace("\"encoding\" : \"png-base64\"", "\"encoding\" : \"jpeg\""), "$.paint.texture.encoding: unknown");
        assertProblem(good.replace("\"width\" : 48", "\"width\" : 47"), "$.paint.texture: the PNG is 48×32, the file says 47×32");
        assertProblem(good.replace("\"vertexCount\" : 4", "\"vertexCount\" : 5"), "$.paint.positions: 12 numbers");
        assertProblem(good.replace("\"face\" : \"crafted face\"", "\"fase\" : \"crafted face\""), "$.paint.fase: unknown field");
        assertProblem(good.replaceFirst("\"triangleUv\" : \\[ 0,", "\"triangleUv\" : [ 9,"), "$.paint.triangleUv[0]: expected an index 0–3");
    }

    private void assertProblem(String json, String expected) throws IOException {
        Path f = dir.resolve("bad.facefit.json");
        Files.writeString(f, json);
        ProjectFormatException e = assertThrows(ProjectFormatException.class, () -> ProjectIO.read(f));
        assertTrue(e.getMessage().contains(expected), e.getMessage());
        assertFalse(e.getMessage().contains("\n"), "one line: " + e.getMessage());
    }
}
