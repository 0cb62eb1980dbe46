package org.facefit.scanner;

import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import static org.junit.jupiter.api.Assertions.*;

/**
 * End-to-end scans over real pty pairs (socat): simulator on one end, client on the other. The
 * received scan must equal what the simulator measured, up to the protocol's 0.01 mm quantisation.
 */
@Tag("serial")
class SerialScanTest {
    static final int STEPS = 90;
    static final int ROWS = 64;
    /** Half the wire quantum of a radius (0.01 mm), plus float rounding. */
    static final double TOL_RADIUS_MM = 0.005 + 1e-4;
    /**
     * Steps whose frames may still be in the pty's buffers when the simulator closes its end: the Linux
     * n_tty line discipline holds up to 4,096 bytes (N_TTY_BUF_SIZE) that the reader has not taken yet,
     * and a step's range and texture frames here are about 64·(2 + 3) bytes plus headers ≈ 350 bytes,
     * so up to 11 steps (2 were allowed first; a loaded CI-like machine lost 3).
     */
    static final int LOST_IN_FLIGHT = 4096 / 350;
    static final ScannerClient.Config TEST_CONFIG = new ScannerClient.Config(400, 2000, 1200, 3);

    static ScanSubject subject;

    @BeforeAll
    static void loadSubject() throws IOException {
        InterleavedU8 photo;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        }
        subject = new ScanSubject(EmbeddedData.genericHead(), photo, 100, new double[] {1.05, 0.97, 1.02});
    }

    /** A simulator on a pty end, on its own thread. */
    static final class RunningSim implements AutoCloseable {
        final ScannerSimulator sim;
        final Thread thread;
        final SerialLink link;

        RunningSim(Path port, FaultPlan faults) throws IOException {
            this(port, faults, 0);
        }

        RunningSim(Path port, FaultPlan faults, int stepMs) throws IOException {
            link = JSerialCommLink.open(port.toString(), SerialSettings.DEFAULT);
            sim = new ScannerSimulator(link, subject, faults, stepMs);
            thread = new Thread(sim, "scanner-sim");
            thread.setDaemon(true);
            thread.start();
        }

        @Override
        public void close() throws Exception {
            sim.stop();
            thread.join(2000);
            link.close();
        }
    }

    record Outcome(ScannerClient.Result result, ScannerException error, List<String> warnings, ScanStore store) {
    }

    static Outcome runScan(FaultPlan faults, Path out, boolean resume) throws Exception {
        List<String> warnings = Collections.synchronizedList(new ArrayList<>());
        try (PtyPair pty = new PtyPair(); RunningSim sim = new RunningSim(pty.a, faults);
             SerialLink link = JSerialCommLink.open(pty.b.toString(), SerialSettings.DEFAULT)) {
            ScannerClient client = new ScannerClient(link, TEST_CONFIG, new ScanListener() {
                @Override
                public void warning(String message) {
                    warnings.add(message);
                }
            });
            ScanStore store = null;
            try {
                Messages.Ident id = client.identify();
                assertEquals(ScannerSimulator.MODEL, id.model());
                client.home();
                if (resume) {
                    store = ScanStore.open(out);
                    return new Outcome(client.resume(store), null, warnings, store);
                }
                store = ScanStore.create(out, STEPS, ROWS, id);
                return new Outcome(client.scan(store), null, warnings, store);
            } catch (ScannerException e) {
                return new Outcome(null, e, warnings, store);
            }
        }
    }

    static void assertMatchesSource(ScanStore store) throws IOException {
        CylindricalScan got = ScanAssembler.assemble(store);
        CylindricalScan want = subject.render(STEPS, ROWS);
        for (int r = 0; r < ROWS; r++) {
            for (int s = 0; s < STEPS; s++) {
                assertEquals(want.valid(s, r), got.valid(s, r), "validity at step " + s + " row " + r);
                if (want.valid(s, r)) assertEquals(want.radius(s, r), got.radius(s, r), TOL_RADIUS_MM, "radius at step " + s + " row " + r);
                assertEquals(want.color(s, r), got.color(s, r), "colour at step " + s + " row " + r);
            }
        }
    }

    @Test
    void cleanScanMatchesSimulatorSource(@TempDir Path tmp) throws Exception {
        Outcome o = runScan(FaultPlan.NONE, tmp.resolve("scan"), false);
        assertNull(o.error(), () -> "scan failed: " + o.error().getMessage());
        assertEquals(ScannerClient.State.DONE, o.result().state());
        assertEquals(STEPS, o.result().complete());
        assertEquals(0, o.result().badFrames());
        assertEquals(ScanStore.Status.COMPLETE, o.store().status());
        assertMatchesSource(ScanStore.open(tmp.resolve("scan")));
    }

    @Test
    void droppedBytesAndBadCrcAreRecoveredByResend(@TempDir Path tmp) throws Exception {
        Outcome o = runScan(FaultPlan.parse("drop:0.05,crc:0.05,garbage:0.05,seed:3"), tmp.resolve("scan"), false);
        assertNull(o.error(), () -> "scan failed: " + o.error().getMessage());
        assertEquals(ScannerClient.State.DONE, o.result().state());
        assertTrue(o.result().badFrames() > 0, "faults were injected, so some frames must have been rejected");
        assertTrue(o.result().resent() > 0, "lost steps must have been asked for again");
        assertTrue(o.warnings().stream().anyMatch(w -> w.contains("at byte")), "warnings name the byte offset");
        assertMatchesSource(ScanStore.open(tmp.resolve("scan")));
    }

    @Test
    void shortStallIsRidden(@TempDir Path tmp) throws Exception {
        Outcome o = runScan(FaultPlan.parse("stall@12,stallms:600"), tmp.resolve("scan"), false);
        assertNull(o.error(), () -> "scan failed: " + o.error().getMessage());
        assertEquals(STEPS, o.result().complete());
        assertMatchesSource(ScanStore.open(tmp.resolve("scan")));
    }

    @Test
    void longStallFailsClearlyThenResumes(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("scan");
        Outcome o = runScan(FaultPlan.parse("stall@30,stallms:2500"), dir, false);
        assertNotNull(o.error(), "a stall longer than the silence timeout must fail the scan");
        assertTrue(o.error().getMessage().contains("silent"), o.error().getMessage());
        assertPartialIntact(dir, 30, 30);
        Outcome r = runScan(FaultPlan.NONE, dir, true);
        assertNull(r.error(), () -> "resume failed: " + r.error().getMessage());
        assertEquals(STEPS, r.result().complete());
        assertMatchesSource(ScanStore.open(dir));
    }

    @Test
    void disconnectKeepsPartialScanWhichResumes(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("scan");
        Outcome o = runScan(FaultPlan.parse("disconnect@40"), dir, false);
        assertNotNull(o.error(), "a disconnect must fail the scan");
        // Bytes in flight when the port closes are lost, so the last few steps may be missing.
        int kept = assertPartialIntact(dir, 40 - LOST_IN_FLIGHT, 40);
        Outcome r = runScan(FaultPlan.NONE, dir, true);
        assertNull(r.error(), () -> "resume failed: " + r.error().getMessage());
        assertEquals(STEPS - kept, r.result().resent(), "resume asks only for the missing steps");
        assertMatchesSource(ScanStore.open(dir));
    }

    static final int CANCEL_AFTER_STEPS = 20;

    @Test
    void cancelStopsTheTurnAndKeepsWhatArrived(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("scan");
        try (PtyPair pty = new PtyPair(); RunningSim sim = new RunningSim(pty.a, FaultPlan.NONE, 5);
             SerialLink link = JSerialCommLink.open(pty.b.toString(), SerialSettings.DEFAULT)) {
            ScannerClient[] holder = new ScannerClient[1];
            ScannerClient client = new ScannerClient(link, TEST_CONFIG, new ScanListener() {
                @Override
                public void progress(int done, int total) {
                    if (done == CANCEL_AFTER_STEPS) holder[0].cancel();
                }
            });
            holder[0] = client;
            Messages.Ident id = client.identify();
            client.home();
            ScannerClient.Result r = client.scan(ScanStore.create(dir, STEPS, ROWS, id));
            assertEquals(ScannerClient.State.CANCELLED, r.state());
            assertTrue(r.complete() >= CANCEL_AFTER_STEPS && r.complete() < STEPS, "kept " + r.complete());
        }
        int kept = assertPartialIntact(dir, CANCEL_AFTER_STEPS, STEPS - 1);
        Outcome resumed = runScan(FaultPlan.NONE, dir, true);
        assertNull(resumed.error());
        assertEquals(STEPS - kept, resumed.result().resent());
        assertMatchesSource(ScanStore.open(dir));
    }

    /**
     * The steps before the fault are on disk, complete, contiguous from 0 and correct; the manifest
     * says partial. Returns how many were kept.
     */
    static int assertPartialIntact(Path dir, int minSteps, int maxSteps) throws IOException {
        ScanStore store = ScanStore.open(dir);
        assertEquals(ScanStore.Status.PARTIAL, store.status());
        int kept = store.completeCount();
        assertTrue(kept >= minSteps && kept <= maxSteps, "steps stored before the fault: " + kept + ", want " + minSteps + ".." + maxSteps);
        assertEquals(kept, store.missingSteps().length > 0 ? store.missingSteps()[0] : STEPS, "the kept steps are 0.." + (kept - 1));
        CylindricalScan want = subject.render(STEPS, ROWS);
        for (int s = 0; s < kept; s++) {
            assertTrue(store.isComplete(s), "step " + s);
            Messages.RangeProfile p = store.range(s);
            for (int r = 0; r < ROWS; r++) {
                if (want.valid(s, r)) assertEquals(want.radius(s, r), p.radiusMm(r), TOL_RADIUS_MM);
            }
        }
        return kept;
    }
}
