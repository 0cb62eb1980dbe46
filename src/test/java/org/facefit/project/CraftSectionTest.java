package org.facefit.project;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.facefit.craft.CraftGesture;
import org.facefit.craft.CraftState;
import org.facefit.craft.PullHandle;
import org.facefit.craft.PullMode;
import org.facefit.facespace.ContourCurve;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The project file's {@code craft} section (format version 4) and the reading of version 3 files, which have none. */
class CraftSectionTest {
    static final int VERTICES = 5;
    @TempDir
    Path dir;

    private static CraftState state() {
        double[] p = new double[3 * VERTICES];
        for (int i = 0; i < p.length; i++) p[i] = Math.sin(i + 0.1) / 3; // values that need all 17 digits
        List<CraftGesture> gs = List.of(new CraftGesture(PullHandle.curvePoint(ContourCurve.NOSE, 2, 3), PullMode.GLOBAL,
                new double[] {0.01, -0.02, 1.0 / 7}),
                new CraftGesture(PullHandle.anywhere(4), PullMode.REGIONAL, new double[] {0, 0, 0.03}));
        return new CraftState(p, gs);
    }

    @Test
    void craftedFaceRoundTripsBitForBit() throws IOException {
        Project p = Project.defaultProject();
        CraftState s = state();
        p.setCraft(s);
        Path f = dir.resolve("c.facefit.json");
        ProjectIO.write(p, f);
        assertTrue(Files.readString(f).contains("\"version\" : " + ProjectIO.VERSION));
        CraftState q = ProjectIO.read(f).craft().orElseThrow();
        assertArrayEquals(s.positions(), q.positions());
        assertEquals(s.gestures().size(), q.gestures().size());
        for (int i = 0; i < s.gestures().size(); i++) {
            CraftGesture a = s.gestures().get(i), b = q.gestures().get(i);
            assertEquals(a.handle(), b.handle());
            assertEquals(a.mode(), b.mode());
            assertArrayEquals(a.pull(), b.pull());
        }
    }

    @Test
    void aProjectWithoutACraftedFaceWritesNoSection() throws IOException {
        Path f = dir.resolve("n.facefit.json");
        ProjectIO.write(Project.defaultProject(), f);
        assertFalse(Files.readString(f).contains("\"craft\""));
        assertTrue(ProjectIO.read(f).craft().isEmpty());
    }

    @Test
    void aVersion3FileIsReadWithItsContentAndNoCraftedFace() throws IOException {
        Project p;
        try (InputStream in = CraftSectionTest.class.getResourceAsStream("v3/version3.facefit.json")) {
            p = ProjectIO.read(in, "version3.facefit.json", null);
        }
        assertTrue(p.craft().isEmpty());
        assertEquals(Project.defaultProject().correspondences().all(), p.correspondences().all());
        assertEquals(Project.defaultProject().contours(), p.contours());
    }

    @Test
    void aBrokenCraftSectionIsOneLineWithItsPath() throws IOException {
        Path f = dir.resolve("b.facefit.json");
        Files.writeString(f, "{\"format\": \"facefit-project\", \"version\": 4, \"mesh\": \"embedded:generic-head\", \"texture\": "
                + "\"embedded:portrait\", \"correspondences\": [], \"craft\": {\"format\": \"facefit-craft\", \"version\": 1, "
                + "\"vertexCount\": 1, \"positions\": [0, \"x\", 0], \"gestures\": []}}");
        ProjectFormatException e = assertThrows(ProjectFormatException.class, () -> ProjectIO.read(f));
        assertTrue(e.getMessage().endsWith("b.facefit.json: $.craft: craft position 1 is not a finite number"), e.getMessage());
    }
}
