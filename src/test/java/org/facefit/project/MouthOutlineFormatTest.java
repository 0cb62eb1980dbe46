package org.facefit.project;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.facefit.correspond.FeatureContour;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The lips' outline contour MOUTH_OUTER in the project file (format version 3) and the reading of older files. */
class MouthOutlineFormatTest {
    @TempDir
    Path dir;

    private static String file(int version, String contours) {
        StringBuilder cs = new StringBuilder();
        for (int i = 0; i < 4; i++) {
            if (i > 0) cs.append(", ");
            cs.append("{\"id\": ").append(i).append(", \"mesh\": {\"vertex\": ").append(10 + i).append("}, \"texture\": [")
                    .append(i).append(", ").append(i * i).append("]}");
        }
        return "{\"format\": \"facefit-project\", \"version\": " + version + ", \"mesh\": \"embedded:generic-head\","
                + " \"texture\": \"embedded:portrait\", \"correspondences\": [" + cs + "], \"contours\": [" + contours + "]}";
    }

    private Project read(String json) throws IOException {
        Path f = dir.resolve("p.json");
        Files.writeString(f, json);
        return ProjectIO.read(f);
    }

    @Test
    void defaultProjectOutlineRoundTripsInTheCurrentVersion() throws IOException {
        Project p = Project.defaultProject();
        FeatureContour outer = p.contour(FeatureContour.Name.MOUTH_OUTER).orElseThrow();
        assertTrue(outer.closed() && outer.isOutline());
        Path f = dir.resolve("d.json");
        ProjectIO.write(p, f);
        assertTrue(Files.readString(f).contains("\"version\" : " + ProjectIO.VERSION));
        Project q = ProjectIO.read(f);
        assertEquals(outer, q.contour(FeatureContour.Name.MOUTH_OUTER).orElseThrow());
        assertEquals(p.contours(), q.contours());
    }

    @Test
    void version2OutlineAloneIsReadAsTheMouthOpening() throws IOException {
        Project p = read(file(2, "{\"name\": \"MOUTH_OUTER\", \"closed\": true, \"ids\": [0, 1, 2, 3]}"));
        assertFalse(p.contour(FeatureContour.Name.MOUTH_OUTER).isPresent());
        FeatureContour inner = p.contour(FeatureContour.Name.MOUTH_INNER).orElseThrow();
        assertEquals(List.of(0, 1, 2, 3), inner.ids());
        assertTrue(inner.closed());
    }

    @Test
    void version2WithBothMouthContoursKeepsBoth() throws IOException {
        Project p = read(file(2, "{\"name\": \"MOUTH_INNER\", \"closed\": true, \"ids\": [0, 1, 2]},"
                + " {\"name\": \"MOUTH_OUTER\", \"closed\": true, \"ids\": [1, 2, 3]}"));
        assertEquals(List.of(0, 1, 2), p.contour(FeatureContour.Name.MOUTH_INNER).orElseThrow().ids());
        assertEquals(List.of(1, 2, 3), p.contour(FeatureContour.Name.MOUTH_OUTER).orElseThrow().ids());
    }

    @Test
    void version3OutlineAloneStaysTheOutline() throws IOException {
        Project p = read(file(3, "{\"name\": \"MOUTH_OUTER\", \"closed\": true, \"ids\": [0, 1, 2, 3]}"));
        assertTrue(p.contour(FeatureContour.Name.MOUTH_OUTER).isPresent());
        assertFalse(p.contour(FeatureContour.Name.MOUTH_INNER).isPresent());
    }
}
