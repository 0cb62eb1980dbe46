package org.facefit.project;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** mapping.fillOutside in the project file (format version 2). */
class RestOfHeadFillOptionTest {
    @TempDir Path dir;

    @Test
    void roundTripsThroughTheProjectFile() throws IOException {
        for (String value : MappingOptions.FILL_OUTSIDE_VALUES) {
            Project p = Project.defaultProject();
            p.setMapping(p.mapping().withFillOutside(value));
            Path f = dir.resolve(value + ".json");
            ProjectIO.write(p, f);
            assertTrue(Files.readString(f).contains("\"fillOutside\" : \"" + value + "\""), Files.readString(f));
            Project q = ProjectIO.read(f);
            assertEquals(value, q.mapping().fillOutside());
            assertEquals(p.mapping(), q.mapping());
            assertEquals(value.equals("auto"), q.mapping().fillsOutside());
        }
    }

    @Test
    void versionOneFilesWithoutTheFieldGetTheDefault() throws IOException {
        String v1 = "{\"format\": \"facefit-project\", \"version\": 1, \"mesh\": \"embedded:generic-head\", \"texture\": \"embedded:portrait\","
                + " \"correspondences\": [], \"mapping\": {\"parameterization\": \"mean-value\", \"region\": \"FACE_BORDER\", \"interpolateContours\": true}}";
        Project p = ProjectIO.read(new ByteArrayInputStream(v1.getBytes(StandardCharsets.UTF_8)), "old.json", null);
        assertEquals(MappingOptions.DEFAULT_FILL_OUTSIDE, p.mapping().fillOutside());
        assertEquals("auto", MappingOptions.DEFAULT_FILL_OUTSIDE);
        String noMapping = "{\"format\": \"facefit-project\", \"version\": 1, \"mesh\": \"embedded:generic-head\", \"texture\": \"embedded:portrait\", \"correspondences\": []}";
        assertTrue(ProjectIO.read(new ByteArrayInputStream(noMapping.getBytes(StandardCharsets.UTF_8)), "old.json", null).mapping().fillsOutside());
        // the embedded default project (a version 1 file) fills
        assertTrue(Project.defaultProject().mapping().fillsOutside());
    }

    @Test
    void anUnknownValueNamesItsPath() {
        String bad = "{\"format\": \"facefit-project\", \"version\": 2, \"mesh\": \"embedded:generic-head\", \"texture\": \"embedded:portrait\","
                + " \"correspondences\": [], \"mapping\": {\"fillOutside\": \"sometimes\"}}";
        ProjectFormatException e = assertThrows(ProjectFormatException.class,
                () -> ProjectIO.read(new ByteArrayInputStream(bad.getBytes(StandardCharsets.UTF_8)), "p.json", null));
        assertTrue(e.getMessage().contains("$.mapping.fillOutside"), e.getMessage());
        assertTrue(e.getMessage().contains("sometimes"), e.getMessage());
        assertEquals(1, e.getMessage().lines().count());
        assertThrows(IllegalArgumentException.class, () -> MappingOptions.defaults().withFillOutside("on"));
    }
}
