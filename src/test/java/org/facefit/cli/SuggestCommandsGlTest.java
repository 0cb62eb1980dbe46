package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.correspond.Correspondence;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code landmarks}, {@code new-project} and {@code map --photo} in-process with the real models:
 * the embedded portrait mapped with no project (0 flips, feature error below 0.5 px), its landmarks
 * file, a project on the embedded head given as a mesh file (points found on its render), and a
 * photo with no face (one line, exit 3).
 */
@Tag("gl")
class SuggestCommandsGlTest {
    static final double MAX_FEATURE_ERROR_PX = 0.5;

    @TempDir
    Path dir;

    private static int run(ByteArrayOutputStream out, ByteArrayOutputStream err, String... args) {
        return Main.run(args, new PrintStream(out, true), new PrintStream(err, true));
    }

    private Path portrait() throws Exception {
        Path p = dir.resolve("portrait.png");
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            Files.copy(in, p);
        }
        return p;
    }

    @Test
    void mapPhotoWithNoProject() throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        Path photo = portrait(), map = dir.resolve("map");
        int code = run(out, err, "map", "--photo", photo.toString(), "--out", map.toString(), "--no-templates", "--size", "200x200");
        assertEquals(0, code, err.toString());
        JsonNode face = new ObjectMapper().readTree(map.resolve("metrics.json").toFile()).get("withoutTemplates").get("face");
        assertEquals(0, face.get("flippedTriangles").intValue(), "flipped triangles");
        assertTrue(face.get("featureErrorMaxPx").doubleValue() < MAX_FEATURE_ERROR_PX, face.toString());
    }

    @Test
    void landmarksFileAndNewProjectOnAMeshFile() throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        Path photo = portrait(), json = dir.resolve("L.json"), png = dir.resolve("L.png");
        int code = run(out, err, "landmarks", photo.toString(), "--out", json.toString(), "--overlay", png.toString());
        assertEquals(0, code, err.toString());
        JsonNode l = new ObjectMapper().readTree(json.toFile());
        assertTrue(l.get("found").booleanValue());
        assertEquals(478, l.get("face").get("landmarks_xyz").size());
        assertEquals(Project.defaultProject().correspondences().size(), l.get("points").size());
        assertEquals(512, ImageFiles.read(png).width);

        Path mesh = dir.resolve("head.obj"), project = dir.resolve("P.json");
        try (InputStream in = EmbeddedData.open(EmbeddedData.HEAD_OBJ)) {
            Files.copy(in, mesh);
        }
        code = run(out, err, "new-project", "--photo", photo.toString(), "--mesh", mesh.toString(), "--out", project.toString());
        assertEquals(0, code, err.toString());
        Project p = ProjectIO.read(project);
        assertEquals(Project.defaultProject().correspondences().size(), p.correspondences().size());
        assertEquals(Project.defaultProject().contours().size(), p.contours().size());
        for (Correspondence c : p.correspondences().all()) assertTrue(c.mesh().isValidFor(EmbeddedData.genericHead()), c.name());
    }

    @Test
    void noFaceIsOneLineAndExit3() throws Exception {
        Path photo = dir.resolve("grey.png");
        var img = Rgba.create(200, 150);
        for (int y = 0; y < 150; y++) for (int x = 0; x < 200; x++) Rgba.set(img, x, y, 0xFF000000 | (y * 255 / 150) * 0x010101);
        ImageFiles.writePng(img, photo);
        for (String[] args : new String[][] {
                {"landmarks", photo.toString(), "--out", dir.resolve("none.json").toString()},
                {"new-project", "--photo", photo.toString(), "--out", dir.resolve("none-p.json").toString()},
                {"map", "--photo", photo.toString(), "--out", dir.resolve("none-map").toString()}}) {
            ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
            assertEquals(3, run(out, err, args), args[0] + ": " + err);
            assertEquals("facefit " + args[0] + ": " + photo + ": no face found", err.toString().strip(), args[0]);
        }
        assertTrue(!Files.exists(dir.resolve("none-p.json")), "new-project wrote nothing");
        assertTrue(!new ObjectMapper().readTree(dir.resolve("none.json").toFile()).get("found").booleanValue());
    }
}
