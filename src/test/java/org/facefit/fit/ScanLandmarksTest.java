package org.facefit.fit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;

import static org.junit.jupiter.api.Assertions.*;

class ScanLandmarksTest {
    /** JSON doubles round-trip exactly (shortest repr), so no tolerance is needed beyond exact equality. */
    static final double TOL_EXACT = 0;

    @Test
    void roundTripsNamedLandmarks(@TempDir Path dir) throws IOException {
        Map<String, double[]> lm = new LinkedHashMap<>();
        lm.put("prn", new double[] {1.25, -3.5, 101.0625});
        lm.put("sn", new double[] {0.1, 0.2, 0.3});
        Path f = dir.resolve("lm.json");
        ScanLandmarks.write(f, lm);
        Map<String, double[]> back = ScanLandmarks.read(f);
        assertEquals(lm.keySet(), back.keySet());
        for (String k : lm.keySet()) assertArrayEquals(lm.get(k), back.get(k), TOL_EXACT, k);
        assertTrue(Files.readString(f).contains(ScanLandmarks.FORMAT));
    }

    @Test
    void bareObjectIsAccepted(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("bare.json");
        Files.writeString(f, "{\"prn\": [1, 2, 3]}");
        assertArrayEquals(new double[] {1, 2, 3}, ScanLandmarks.read(f).get("prn"), TOL_EXACT);
    }

    @Test
    void badValueNamesFileAndLandmark(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("bad.json");
        Files.writeString(f, "{\"landmarks\": {\"prn\": [1, \"x\", 3]}}");
        IOException e = assertThrows(IOException.class, () -> ScanLandmarks.read(f));
        assertTrue(e.getMessage().contains("bad.json") && e.getMessage().contains("\"prn\""), e.getMessage());
    }

    @Test
    void brokenJsonNamesTheLine(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("broken.json");
        Files.writeString(f, "{\n\"landmarks\": {\n\"prn\": [1, 2,\n");
        IOException e = assertThrows(IOException.class, () -> ScanLandmarks.read(f));
        assertTrue(e.getMessage().contains("broken.json: line "), e.getMessage());
    }
}
