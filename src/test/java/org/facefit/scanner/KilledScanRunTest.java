package org.facefit.scanner;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.facefit.mesh.io.MeshIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code scan} (against the simulator on a pty pair) and {@code fit-scan} killed (SIGKILL) at many
 * moments of their runs, each in a process of its own: what is on disk afterwards is always valid
 * (a scan store that opens, a project with the mesh and report of the same run), a killed scan
 * completed with {@code --resume} gives files byte-identical to an uninterrupted scan, and no
 * temporary file or staging folder survives the next complete run.
 */
@Tag("serial")
class KilledScanRunTest {
    /** Kill points, as fractions of the duration of an uninterrupted run. */
    static final double[] KILL_AT = {0.15, 0.35, 0.55, 0.75, 0.9, 1.0};
    static final String[] SCAN_FILES = {"texture.png", "face.png", "range.pfm", "points.ply", "scan.json"};
    static final String STEPS = "60";
    static final String ROWS = "48";
    static final long RUN_LIMIT_S = 120;

    @TempDir
    Path dir;

    private Process start(String... args) throws IOException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> cmd = new ArrayList<>(List.of(java, "-Xmx1g", "-cp", System.getProperty("java.class.path"),
                "org.facefit.launch.Launcher"));
        cmd.addAll(List.of(args));
        return new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(dir.resolve("log.txt").toFile()).start();
    }

    /** Waits for the run to end or kills it after {@code ms}; true when it ended by itself. */
    private static boolean endOrKill(Process p, long ms) throws InterruptedException {
        if (p.waitFor(ms, TimeUnit.MILLISECONDS)) return true;
        p.destroyForcibly();
        p.waitFor();
        return false;
    }

    private void assertRunOk(Process p) throws Exception {
        assertTrue(p.waitFor(RUN_LIMIT_S, TimeUnit.SECONDS), "run finishes");
        assertEquals(0, p.exitValue(), Files.readString(dir.resolve("log.txt")));
    }

    private Process scan(PtyPair pty, Path out, boolean resume) throws IOException {
        List<String> a = new ArrayList<>(List.of("scan", "--port", pty.b.toString(), "--out", out.toString(), "--steps", STEPS,
                "--rows", ROWS, "--timeout", "400"));
        if (resume) a.add("--resume");
        return start(a.toArray(String[]::new));
    }

    private List<String> leftovers() throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            return s.map(p -> p.getFileName().toString())
                    .filter(n -> n.endsWith(".tmp") || n.contains(".partial.") || n.contains(".group.")).toList();
        }
    }

    /** A clean scan in a child process; its duration in ms. */
    private long cleanScan(Path out) throws Exception {
        try (PtyPair pty = new PtyPair(); SerialScanTest.RunningSim sim = new SerialScanTest.RunningSim(pty.a, FaultPlan.NONE)) {
            long t0 = System.nanoTime();
            Process p = scan(pty, out, false);
            assertRunOk(p);
            return (System.nanoTime() - t0) / 1_000_000;
        }
    }

    @Test
    void killedScansResumeToTheCleanResult() throws Exception {
        SerialScanTest.loadSubject();
        Path clean = dir.resolve("clean"), killed = dir.resolve("killed");
        long ms = cleanScan(clean);
        int partial = 0;
        for (double f : KILL_AT) {
            try (PtyPair pty = new PtyPair(); SerialScanTest.RunningSim sim = new SerialScanTest.RunningSim(pty.a, FaultPlan.NONE)) {
                endOrKill(scan(pty, killed, ScanStore.exists(killed)), (long) (f * ms));
            }
            if (ScanStore.exists(killed)) {
                ScanStore store = ScanStore.open(killed);
                assertEquals(Integer.parseInt(STEPS), store.steps(), "a store that opens after a kill at " + f);
                if (store.missingSteps().length > 0) {
                    partial++;
                    assertFalse(Files.exists(killed.resolve("points.ply")), "no assembled file beside a partial scan");
                }
            }
        }
        assertTrue(partial > 0, "some kill landed during the turn");
        try (PtyPair pty = new PtyPair(); SerialScanTest.RunningSim sim = new SerialScanTest.RunningSim(pty.a, FaultPlan.NONE)) {
            assertRunOk(scan(pty, killed, ScanStore.exists(killed)));
        }
        for (String f : SCAN_FILES) {
            if (f.equals("scan.json")) continue;
            assertArrayEquals(Files.readAllBytes(clean.resolve(f)), Files.readAllBytes(killed.resolve(f)), f + " as from a clean scan");
        }
        assertEquals(List.of(), leftovers(), "no temporary file survives a complete run");
    }

    /** The project, its mesh and its report are there and belong to one run (the report names the scan of that run). */
    private static void assertOneFit(Path proj, Path scan) throws IOException {
        Path parent = proj.getParent();
        try (Stream<Path> s = Files.list(parent)) {
            List<String> names = s.map(p -> p.getFileName().toString()).sorted().toList();
            assertEquals(List.of("p2-fitted.obj", "p2-scan-fit.json", "p2.json"), names.stream().filter(n -> !n.startsWith(".")).toList());
        }
        JsonNode p = new ObjectMapper().readTree(proj.toFile());
        assertEquals("p2-fitted.obj", p.get("mesh").asText());
        assertTrue(p.get("texture").asText().contains(scan.getFileName().toString()), p.get("texture").asText());
        assertTrue(MeshIO.read(parent.resolve("p2-fitted.obj")).vertexCount() > 0);
        JsonNode fit = new ObjectMapper().readTree(parent.resolve("p2-scan-fit.json").toFile());
        assertEquals(scan.toAbsolutePath().toString(), fit.get("scan").asText(), "the report of the same run as the project");
    }

    @Test
    void killedFitScansLeaveTheOldOrTheNewProject() throws Exception {
        SerialScanTest.loadSubject();
        Path scanA = dir.resolve("scanA"), scanB = dir.resolve("scanB");
        cleanScan(scanA);
        cleanScan(scanB);
        Path proj = dir.resolve("out/p2.json");
        long t0 = System.nanoTime();
        assertRunOk(start("fit-scan", "--scan", scanA.toString(), "--out", proj.toString()));
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertOneFit(proj, scanA);
        Path current = scanA;
        int kills = 0;
        for (double f : KILL_AT) {
            Path next = current == scanA ? scanB : scanA;
            boolean ended = endOrKill(start("fit-scan", "--scan", next.toString(), "--out", proj.toString()), (long) (f * ms));
            if (!ended) kills++;
            Path got = Path.of(new ObjectMapper().readTree(proj.getParent().resolve("p2-scan-fit.json").toFile()).get("scan").asText());
            assertTrue(got.equals(current.toAbsolutePath()) || got.equals(next.toAbsolutePath()), got.toString());
            if (ended) assertEquals(next.toAbsolutePath(), got, Files.readString(dir.resolve("log.txt")));
            current = got.equals(next.toAbsolutePath()) ? next : current;
            assertOneFit(proj, current);
        }
        assertTrue(kills > 0, "some fit-scan was killed before its end");
        assertRunOk(start("fit-scan", "--scan", scanA.toString(), "--out", proj.toString()));
        assertOneFit(proj, scanA);
        assertEquals(List.of(), leftovers(), "no temporary file or staging folder survives a complete run");
    }
}
