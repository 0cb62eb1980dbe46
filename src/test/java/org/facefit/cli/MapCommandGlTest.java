package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

@Tag("gl")
class MapCommandGlTest {
    static final double MAX_FEATURE_ERROR_PX = 0.5;
    /** A render shows the head: at least this fraction of pixels differ from the top-left (background) pixel. */
    static final double MIN_HEAD_FRACTION = 0.05;

    @Test
    void mapsTheDefaultProjectEndToEnd(@TempDir Path dir) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"map", "--out", dir.toString(), "--size", "200x200"}, new PrintStream(out), new PrintStream(err));
        assertEquals(0, code, err.toString());
        for (String f : new String[] {"head.obj", "head.mtl", "head-templates.obj", "texture.png", "photo.png", "texture-templates.png", "uv.png", "uv-templates.png", "metrics.json"}) {
            assertTrue(Files.size(dir.resolve(f)) > 0, f);
        }
        JsonNode m = new ObjectMapper().readTree(dir.resolve("metrics.json").toFile());
        for (String k : new String[] {"withoutTemplates", "withTemplates"}) {
            JsonNode q = m.get(k).get("wholeHead");
            assertTrue(q.get("featureErrorMaxPx").asDouble() < MAX_FEATURE_ERROR_PX, k);
            assertEquals(0, q.get("degenerateTriangles").asInt(), k);
        }
        assertTrue(m.get("rendered").asBoolean());
        for (String v : new String[] {"front", "side", "three-quarter", "templates-front", "templates-side", "templates-three-quarter"}) {
            InterleavedU8 img = ImageFiles.read(dir.resolve(v + ".png"));
            int bg = Rgba.get(img, 0, 0), differ = 0;
            for (int y = 0; y < img.height; y++) for (int x = 0; x < img.width; x++) if (Rgba.get(img, x, y) != bg) differ++;
            assertTrue(differ > MIN_HEAD_FRACTION * img.width * img.height, v + ": " + differ + " head pixels");
        }
    }

    @Test
    void mapOptionsReachMetrics(@TempDir Path dir) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"map", "--out", dir.toString(), "--size", "64x64", "--no-templates",
                "--parameterization", "shape-preserving", "--interpolate-contours", "false"}, new PrintStream(out), new PrintStream(err));
        assertEquals(0, code, err.toString());
        JsonNode m = new ObjectMapper().readTree(dir.resolve("metrics.json").toFile());
        assertEquals("shape-preserving", m.get("mapping").get("parameterization").asText());
        assertEquals(false, m.get("mapping").get("interpolateContours").asBoolean());
        // the lips' outline points: interior constraints of the default project
        assertEquals(org.facefit.project.Project.defaultProject().contour(org.facefit.correspond.FeatureContour.Name.MOUTH_OUTER)
                .orElseThrow().size(), m.get("interiorConstraints").asInt());
        assertTrue(m.get("withoutTemplates").get("wholeHead").get("featureErrorMaxPx").asDouble() < MAX_FEATURE_ERROR_PX);
    }
}
