package org.facefit.project;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class ProjectIOTest {
    /** Doubles survive the JSON round trip exactly (Jackson writes the shortest exact representation). */
    static final double TOL_ROUND_TRIP = 0.0;

    @TempDir
    Path dir;

    static Project sample() {
        Project p = new Project("heads/mine.obj", "/abs/photo.png");
        Correspondence a = p.correspondences().add(SurfacePoint.ofVertex(12), new TexturePoint(100.25, 40.125), "en_l");
        Correspondence b = p.correspondences().add(SurfacePoint.onTriangle(7, 0.2, 0.3, 0.5), new TexturePoint(0.1, 1e-3), null);
        Correspondence c = p.correspondences().add(SurfacePoint.ofVertex(99), new TexturePoint(511.999, 3), "ex_l");
        p.correspondences().remove(b.id());
        Correspondence d = p.correspondences().add(SurfacePoint.onTriangle(8, 1.0 / 3, 1.0 / 3, 1.0 / 3), new TexturePoint(5, 6), "x");
        p.setContour(new FeatureContour(FeatureContour.Name.LEFT_EYE, true, List.of(a.id(), c.id(), d.id())));
        p.setContour(new FeatureContour(FeatureContour.Name.MOUTH_OUTER, false, List.of(d.id(), a.id())));
        p.setTemplate("mouth", new TemplateSettings(false, Map.of("L_M", 0.51, "h_1", -0.02)));
        p.setTemplate("left-eye", TemplateSettings.openDefaults());
        p.setMapping(new MappingOptions("mean-value", FeatureContour.Name.LEFT_EYE, false));
        return p;
    }

    @Test
    void roundTripKeepsEverything() throws IOException {
        Project p = sample();
        Path f = dir.resolve("sub/p.facefit.json");
        ProjectIO.write(p, f);
        Project q = ProjectIO.read(f);
        assertEquals(p.meshSource(), q.meshSource());
        assertEquals(p.textureSource(), q.textureSource());
        assertEquals(p.correspondences().all(), q.correspondences().all());
        assertEquals(p.correspondences().nextId() - 1, q.correspondences().nextId() - 1, "highest id survives, so new ids stay fresh");
        assertEquals(p.contours(), q.contours());
        assertEquals(p.templates(), q.templates());
        assertEquals(p.mapping(), q.mapping());
        assertEquals(q.correspondences().get(1).texture().y(), 3, TOL_ROUND_TRIP);
        // writing the read project gives the same bytes
        Path g = dir.resolve("again.json");
        ProjectIO.write(q, g);
        assertEquals(Files.readString(f), Files.readString(g));
    }

    @Test
    void relativeSourcesResolveAgainstTheProjectFolder() throws IOException {
        Path f = dir.resolve("work/p.json");
        ProjectIO.write(sample(), f);
        Project q = ProjectIO.read(f);
        assertEquals(dir.resolve("work/heads/mine.obj").toAbsolutePath().normalize(), q.resolve(q.meshSource()));
        assertEquals(Path.of("/abs/photo.png"), q.resolve(q.textureSource()));
        assertNull(q.resolve(Project.EMBEDDED_HEAD));
    }

    @Test
    void saveReplacesTheOldFileAndLeavesNoTemporaryFiles() throws IOException {
        Path f = dir.resolve("p.json");
        Files.writeString(f, "old contents");
        ProjectIO.write(sample(), f);
        assertTrue(Files.readString(f).contains("\"facefit-project\""));
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(List.of(f), s.toList(), "only the project file is left in its folder");
        }
    }

    @Test
    void failedSaveKeepsTheOldFile() throws IOException {
        Path f = dir.resolve("p.json");
        Files.writeString(f, "old contents");
        Project p = sample();
        // a texture source Jackson can write but a directory in the way of the target cannot be replaced
        Path blocked = dir.resolve("blocked");
        Files.createDirectories(blocked.resolve("child"));
        assertThrows(IOException.class, () -> ProjectIO.write(p, blocked));
        assertEquals("old contents", Files.readString(f));
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(2, s.count(), "no temporary file left behind");
        }
    }

    @Test
    void missingFileIsAOneLineError() {
        ProjectFormatException e = assertThrows(ProjectFormatException.class, () -> ProjectIO.read(dir.resolve("nope.json")));
        assertTrue(e.getMessage().endsWith("nope.json: no such file"), e.getMessage());
    }

    @Test
    void folderIsAOneLineError() throws IOException {
        Path sub = Files.createDirectories(dir.resolve("a-folder"));
        ProjectFormatException e = assertThrows(ProjectFormatException.class, () -> ProjectIO.read(sub));
        assertTrue(e.getMessage().endsWith("a-folder: is a folder, not a project file"), e.getMessage());
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "syntax-missing-comma.json | 5:3: JSON syntax error",
        "truncated.json            | 7:1: JSON syntax error: Unexpected end-of-input: expected close marker for Array (opened at line 6, column 22)",
        "empty.json                | the file is empty",
        "newer-version.json        | $.version: format version 6 is newer than this FaceFit reads (up to 5)",
        "wrong-format.json         | $.format: expected \"facefit-project\"",
        "missing-mesh.json         | $.mesh: missing field",
        "texture-one-number.json   | $.correspondences[1].texture: expected 2 numbers, found 1",
        "duplicate-id.json         | $.correspondences[1].id: id 0 is used twice",
        "barycentric-sum.json      | $.correspondences[0].mesh.barycentric: barycentric coordinates sum to 1.5",
        "contour-missing-id.json   | $.contours[0].ids[1]: no correspondence has id 7",
        "contour-unknown-name.json | $.contours[0].name: unknown value \"LEFT_EYEBROW\"",
        "mapping-unknown.json      | $.mapping.parameterization: unknown parameterization \"magic\"",
        "template-open-string.json | $.templates.mouth.open: expected true or false, found the string \"yes\"",
        "unknown-field.json        | $.colour: unknown field",
        "version-fraction.json     | $.version: expected an integer, found the number 1.5",
        "trailing-garbage.json     | JSON syntax error: unexpected content after the end of the top-level object",
        "root-array.json           | $: expected an object, found an array",
        "blank-mesh.json           | $.mesh: must not be empty",
    })
    void brokenFilesGiveOneLineMessagesNamingFileAndPlace(String file, String expected) throws IOException {
        String name = "broken/" + file;
        try (InputStream in = ProjectIOTest.class.getResourceAsStream(name)) {
            assertTrue(in != null, "test resource " + name);
            ProjectFormatException e = assertThrows(ProjectFormatException.class, () -> ProjectIO.read(in, name, null));
            String msg = e.getMessage();
            assertTrue(msg.startsWith(name + ":"), msg);
            assertTrue(msg.contains(expected), "expected \"" + expected + "\" in: " + msg);
            assertFalse(msg.contains("\n"), "one line: " + msg);
        }
    }
}
