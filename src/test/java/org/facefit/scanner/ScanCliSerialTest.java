package org.facefit.scanner;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.facefit.cli.Main;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;

/** ./facefit scan and fit-scan against the simulator over a real pty pair. */
@Tag("serial")
class ScanCliSerialTest {
    /** Per-axis scale recovered from a 90 × 64 scan (coarse: 4° steps): within 3 %. */
    static final double TOL_SCALE_REL = 0.03;

    static int run(ByteArrayOutputStream out, ByteArrayOutputStream err, String... args) {
        return Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    @Test
    void scanThenFitScanWritesProjectAndFiles(@TempDir Path tmp) throws Exception {
        SerialScanTest.loadSubject();
        Path scanDir = tmp.resolve("scan");
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        try (PtyPair pty = new PtyPair(); SerialScanTest.RunningSim sim = new SerialScanTest.RunningSim(pty.a, FaultPlan.parse("crc:0.03,seed:11"))) {
            int code = run(out, err, "scan", "--port", pty.b.toString(), "--out", scanDir.toString(), "--steps", "90", "--rows", "64", "--timeout", "400");
            assertEquals(0, code, () -> "scan failed: " + err);
            // A second scan into the same folder is refused with a one-line hint.
            ByteArrayOutputStream err2 = new ByteArrayOutputStream();
            assertEquals(2, run(new ByteArrayOutputStream(), err2, "scan", "--port", pty.b.toString(), "--out", scanDir.toString()));
            assertTrue(err2.toString().contains("already holds a scan (90 of 90 steps)"), err2.toString());
            assertEquals(1, err2.toString().strip().lines().count());
        }
        InterleavedU8 tex = ImageFiles.read(scanDir.resolve("texture.png"));
        assertEquals(90, tex.width);
        assertEquals(64, tex.height);
        for (String f : new String[] {"face.png", "range.pfm", "points.ply", "scan.json"}) assertTrue(Files.exists(scanDir.resolve(f)), f);

        Path proj = tmp.resolve("out/p2.json");
        ByteArrayOutputStream fout = new ByteArrayOutputStream(), ferr = new ByteArrayOutputStream();
        int code = run(fout, ferr, "fit-scan", "--scan", scanDir.toString(), "--out", proj.toString(), "--anisotropic");
        assertEquals(0, code, () -> "fit-scan failed: " + ferr);
        JsonNode p = new ObjectMapper().readTree(proj.toFile());
        assertEquals("p2-fitted.obj", p.get("mesh").asText());
        assertTrue(p.get("texture").asText().endsWith("face.png"));
        assertTrue(Files.size(tmp.resolve("out/p2-fitted.obj")) > 0);
        JsonNode fit = new ObjectMapper().readTree(tmp.resolve("out/p2-scan-fit.json").toFile());
        double[] want = SerialScanTest.subject.scale();
        for (int a = 0; a < 3; a++) {
            double s = fit.get("transform").get("scale").get(a).asDouble() / 100;
            assertEquals(want[a], s, want[a] * TOL_SCALE_REL, "scale axis " + a);
        }
    }
}
