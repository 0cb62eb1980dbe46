package org.facefit.ui.scan;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.facefit.scanner.ScanStore;
import org.facefit.scanner.ScanSubject;
import org.facefit.scanner.ScannerClient;
import org.facefit.scanner.SerialLink;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The scan controller (no window) against the simulator over a real socat pty pair. */
@Tag("serial")
class ScanControllerSerialTest {
    static final int STEPS = 36;
    static final int ROWS = 32;
    static final long WAIT_S = 20;
    static final ScannerClient.Config CONFIG = new ScannerClient.Config(400, 2000, 1500, 3);
    static ScanSubject subject;

    @TempDir
    Path dir;

    @BeforeAll
    static void load() throws Exception {
        subject = Pty.subject();
    }

    @Test
    void fullScanFillsThePreviewWithWhatIsOnDisk() throws Exception {
        Path folder = dir.resolve("scan");
        ScanController c;
        try (Pty pty = new Pty().simulator(subject, 0); SerialLink link = pty.openHost()) {
            c = new ScanController(link, CONFIG, new ScanController.Job(folder, STEPS, ROWS, false), null).start();
            assertTrue(c.awaitEnd(WAIT_S, TimeUnit.SECONDS), "the scan ended");
        }
        assertEquals(ScanController.Outcome.COMPLETE, c.outcome(), c.message());
        ScanPreview p = c.preview();
        assertEquals(STEPS, p.filledCount());
        // The preview shows exactly the assembled texture (same column layout, same colours).
        InterleavedU8 tex = ImageFiles.read(folder.resolve("texture.png"));
        assertEquals(STEPS, tex.width);
        assertEquals(ROWS, tex.height);
        for (int y = 0; y < ROWS; y++) {
            for (int x = 0; x < STEPS; x++) {
                assertEquals(Rgba.get(tex, x, y) & 0xFFFFFF, p.texture().getRGB(x, y) & 0xFFFFFF, "pixel " + x + "," + y);
            }
        }
        int withRange = 0;
        for (int y = 0; y < ROWS; y++) for (int x = 0; x < STEPS; x++) if (!Double.isNaN(p.radiusAt(x, y))) withRange++;
        assertTrue(withRange > STEPS * ROWS / 2, "most samples hit the head: " + withRange);
        for (String f : new String[] {"face.png", "range.pfm", "points.ply", "scan.json"}) assertTrue(Files.exists(folder.resolve(f)), f);
    }

    @Test
    void cancelKeepsThePartialScanAndResumeCompletesIt() throws Exception {
        Path folder = dir.resolve("partial");
        ScanController c;
        try (Pty pty = new Pty().simulator(subject, 30); SerialLink link = pty.openHost()) {
            int[] seen = {0};
            ScanController[] self = new ScanController[1];
            c = new ScanController(link, CONFIG, new ScanController.Job(folder, STEPS, ROWS, false), new ScanController.Listener() {
                @Override
                public void progress(int done, int total) {
                    seen[0] = done;
                    if (done >= 8) self[0].cancel();
                }
            });
            self[0] = c;
            c.start();
            assertTrue(c.awaitEnd(WAIT_S, TimeUnit.SECONDS));
        }
        assertEquals(ScanController.Outcome.CANCELLED, c.outcome(), c.message());
        ScanStore partial = ScanStore.open(folder);
        int kept = partial.completeCount();
        assertTrue(kept >= 8 && kept < STEPS, "kept " + kept);
        assertEquals(kept, c.preview().filledCount(), "the preview shows what is on disk");

        ScanController r;
        try (Pty pty = new Pty().simulator(subject, 0); SerialLink link = pty.openHost()) {
            r = new ScanController(link, CONFIG, new ScanController.Job(folder, 0, 0, true), null).start();
            assertTrue(r.awaitEnd(WAIT_S, TimeUnit.SECONDS));
        }
        assertEquals(ScanController.Outcome.COMPLETE, r.outcome(), r.message());
        assertEquals(STEPS, r.preview().filledCount());
        assertEquals(0, ScanStore.open(folder).missingSteps().length);
        assertTrue(Files.exists(folder.resolve("texture.png")));
    }
}
