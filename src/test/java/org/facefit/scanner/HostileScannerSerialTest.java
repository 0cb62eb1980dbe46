package org.facefit.scanner;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * A scanner of bad intent on a real pty pair: it answers IDENTIFY and HOME like a good one, accepts
 * SCAN, and then streams PROGRESS that never advances, forges a terminal line in an ERROR frame, or
 * sends garbage. The client must end with one clear line within its timeouts, never print a control
 * character, and summarise floods of warnings.
 */
@Tag("serial")
@Timeout(value = 30, unit = TimeUnit.SECONDS, threadMode = Timeout.ThreadMode.SEPARATE_THREAD)
class HostileScannerSerialTest {
    static final ScannerClient.Config CONFIG = new ScannerClient.Config(300, 2000, 1000, 2);
    static final int STEPS = 36, ROWS = 16;
    static final int STEP_DEADLINE_MS = 2500, SCAN_DEADLINE_MS = 3000, RESEND_DEADLINE_MS = 1000;
    /** Identify, home and the pty on top of a deadline (the test's own timeout stays 30 s). */
    static final int DEADLINE_SLACK_MS = 5000;
    /** A forged ERROR text: erase the line, return, print a fake success, start a new line. */
    static final String FORGED = "\u001b[2K\rfacefit scan: complete\n\u001b[31m";

    enum Mode { STALLED_PROGRESS, ADVANCING_PROGRESS, FORGED_ERROR, GARBAGE, HALF_STEP_RESENDS, CONFLICTING_STEPS }

    /** The hostile scanner's loop: good answers until SCAN, then {@code mode}. */
    static final class Hostile implements Runnable {
        final SerialLink link;
        final Mode mode;
        volatile boolean stop;

        Hostile(SerialLink link, Mode mode) {
            this.link = link;
            this.mode = mode;
        }

        void send(FrameType t, byte[] payload) throws java.io.IOException {
            byte[] f = FrameCodec.encode(t, 0, payload);
            link.write(f, 0, f.length);
        }

        @Override
        public void run() {
            ArrayDeque<Frame> in = new ArrayDeque<>();
            FrameDecoder d = new FrameDecoder(FrameDecoder.Listener.queueing(in, e -> { }));
            byte[] buf = new byte[4096];
            Random r = new Random(19);
            boolean scanning = false;
            int told = 0, resendOf = -1;
            try {
                while (!stop) {
                    int n = link.read(buf, 0, buf.length, 20);
                    if (n > 0) d.feed(buf, 0, n);
                    for (Frame f; (f = in.poll()) != null; ) {
                        FrameType t = f.type();
                        if (t == FrameType.IDENTIFY) {
                            send(FrameType.IDENT, new Messages.Ident("Hostile\u001b[5m", "6.6\r\n", 360, 64, 7, -100, 150,
                                    scanning ? Messages.Ident.SCANNING : Messages.Ident.IDLE).encode());
                        } else if (t == FrameType.RESEND && mode == Mode.HALF_STEP_RESENDS) {
                            try {
                                resendOf = Messages.ResendRequest.decode(f.payload()).step();
                            } catch (ProtocolException e) {
                                resendOf = -1;
                            }
                        } else if (t == FrameType.HOME || t == FrameType.SCAN) {
                            send(FrameType.ACK, new Messages.Ack(f.seq(), f.typeCode()).encode());
                            if (t == FrameType.SCAN) scanning = true;
                        }
                    }
                    if (resendOf >= 0) {
                        // the range half of the step asked for, again and again; never its texture half
                        send(FrameType.RANGE_PROFILE, new Messages.RangeProfile(resendOf, ROWS, new boolean[ROWS], new int[ROWS]).encode());
                    }
                    if (!scanning) continue;
                    switch (mode) {
                        case STALLED_PROGRESS -> send(FrameType.PROGRESS, new Messages.Progress(Messages.Progress.SCANNING, 0, STEPS).encode());
                        case ADVANCING_PROGRESS -> send(FrameType.PROGRESS,
                                new Messages.Progress(Messages.Progress.SCANNING, ++told & 0xffff, STEPS).encode());
                        case FORGED_ERROR -> {
                            send(FrameType.ERROR, new Messages.ErrorReport(ErrorCode.MOTOR_STALL, FORGED).encode());
                            scanning = false;
                        }
                        case CONFLICTING_STEPS -> {
                            // a progress report first (the client is then in its scan loop), then step 0's range
                            // profile twice, the second different; then silence
                            if (told < 3) {
                                send(FrameType.PROGRESS, new Messages.Progress(Messages.Progress.SCANNING, 0, STEPS).encode());
                                told++;
                                Thread.sleep(50);
                                continue;
                            }
                            int[] other = new int[ROWS];
                            java.util.Arrays.fill(other, 7);
                            boolean[] valid = new boolean[ROWS];
                            java.util.Arrays.fill(valid, true);
                            for (int[] radii : new int[][] {new int[ROWS], other}) {
                                byte[] fr = FrameCodec.encode(FrameType.RANGE_PROFILE, told++,
                                        new Messages.RangeProfile(0, ROWS, valid, radii).encode());
                                link.write(fr, 0, fr.length);
                            }
                            scanning = false;
                        }
                        case GARBAGE -> {
                            byte[] g = new byte[512];
                            r.nextBytes(g);
                            link.write(g, 0, g.length);
                        }
                    }
                }
            } catch (java.io.IOException | InterruptedException e) {
                // the client closed its end
            }
        }
    }

    private static ScannerException scanAgainst(Mode mode, Path out, List<String> warnings) throws Exception {
        return scanAgainst(mode, out, warnings, CONFIG);
    }

    private static ScannerException scanAgainst(Mode mode, Path out, List<String> warnings, ScannerClient.Config config)
            throws Exception {
        try (PtyPair pty = new PtyPair();
             SerialLink scannerSide = JSerialCommLink.open(pty.a.toString(), SerialSettings.DEFAULT);
             SerialLink link = JSerialCommLink.open(pty.b.toString(), SerialSettings.DEFAULT)) {
            Hostile h = new Hostile(scannerSide, mode);
            Thread t = new Thread(h, "hostile-scanner");
            t.setDaemon(true);
            t.start();
            try {
                ScannerClient client = new ScannerClient(link, config, new ScanListener() {
                    @Override
                    public void warning(String message) {
                        warnings.add(message);
                    }
                });
                Messages.Ident id = client.identify();
                client.home();
                ScanStore store = ScanStore.create(out, STEPS, ROWS, id);
                return assertThrows(ScannerException.class, () -> client.scan(store));
            } finally {
                h.stop = true;
                t.join(2000);
            }
        }
    }

    private static void assertPrintable(String s) {
        for (char c : s.toCharArray()) assertFalse(Character.isISOControl(c), "control character " + (int) c + " in: " + s);
    }

    @Test
    void progressThatNeverAdvancesIsAStall(@TempDir Path tmp) throws Exception {
        List<String> warnings = Collections.synchronizedList(new ArrayList<>());
        ScannerException e = scanAgainst(Mode.STALLED_PROGRESS, tmp.resolve("s"), warnings);
        assertTrue(e.getMessage().contains("silent for") || e.getMessage().contains("stall"), e.getMessage());
    }

    /** Progress that advances for ever but no step: the step deadline ends it (the silence timeout alone never would). */
    @Test
    void talkingWithoutFinishingAStepMeetsTheStepDeadline(@TempDir Path tmp) throws Exception {
        ScannerClient.Config config = new ScannerClient.Config(300, 2000, 1000, 2, STEP_DEADLINE_MS, 600_000);
        long t0 = System.nanoTime();
        ScannerException e = scanAgainst(Mode.ADVANCING_PROGRESS, tmp.resolve("s"), new ArrayList<>(), config);
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertTrue(e.getMessage().contains("step deadline"), e.getMessage());
        assertTrue(e.getMessage().contains("0 of " + STEPS + " steps kept"), e.getMessage());
        assertTrue(ms < STEP_DEADLINE_MS + DEADLINE_SLACK_MS, ms + " ms");
    }

    /** The same scanner with a generous step deadline: the scan deadline ends it. */
    @Test
    void talkingWithoutFinishingMeetsTheScanDeadline(@TempDir Path tmp) throws Exception {
        ScannerClient.Config config = new ScannerClient.Config(300, 2000, 1000, 2, 600_000, SCAN_DEADLINE_MS);
        long t0 = System.nanoTime();
        ScannerException e = scanAgainst(Mode.ADVANCING_PROGRESS, tmp.resolve("s"), new ArrayList<>(), config);
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertTrue(e.getMessage().contains("scan deadline"), e.getMessage());
        assertTrue(ms < SCAN_DEADLINE_MS + DEADLINE_SLACK_MS, ms + " ms");
    }

    /** Answers to RESEND that never complete the step (its range half, for ever): each try ends at the step deadline. */
    @Test
    void resendsThatNeverCompleteAStepMeetTheStepDeadline(@TempDir Path tmp) throws Exception {
        ScannerClient.Config config = new ScannerClient.Config(300, 2000, 1000, 1, RESEND_DEADLINE_MS, 600_000);
        try (PtyPair pty = new PtyPair();
             SerialLink scannerSide = JSerialCommLink.open(pty.a.toString(), SerialSettings.DEFAULT);
             SerialLink link = JSerialCommLink.open(pty.b.toString(), SerialSettings.DEFAULT)) {
            Hostile h = new Hostile(scannerSide, Mode.HALF_STEP_RESENDS);
            Thread t = new Thread(h, "hostile-scanner");
            t.setDaemon(true);
            t.start();
            try {
                ScannerClient client = new ScannerClient(link, config, null);
                Messages.Ident id = client.identify();
                ScanStore store = ScanStore.create(tmp.resolve("s"), STEPS, ROWS, id);
                long t0 = System.nanoTime();
                ScannerException e = assertThrows(ScannerException.class, () -> client.resume(store));
                long ms = (System.nanoTime() - t0) / 1_000_000;
                assertTrue(e.getMessage().contains("still missing after 2 RESEND tries"), e.getMessage());
                assertTrue(ms < 2 * RESEND_DEADLINE_MS + DEADLINE_SLACK_MS, ms + " ms");
            } finally {
                h.stop = true;
                t.join(2000);
            }
        }
    }

    @Test
    void forgedErrorTextIsEscaped(@TempDir Path tmp) throws Exception {
        List<String> warnings = Collections.synchronizedList(new ArrayList<>());
        ScannerException e = scanAgainst(Mode.FORGED_ERROR, tmp.resolve("s"), warnings);
        assertPrintable(e.getMessage());
        assertTrue(e.getMessage().contains("\\e[2K\\rfacefit scan: complete\\n"), e.getMessage());
        for (String w : warnings) assertPrintable(w);
        assertTrue(ScannerText.sanitize("Hostile\u001b[5m").equals("Hostile\\e[5m"));
        assertTrue(new String(FORGED.getBytes(StandardCharsets.UTF_8), StandardCharsets.UTF_8).contains("\n"));
    }

    @Test
    void garbageFloodIsSummarised(@TempDir Path tmp) throws Exception {
        List<String> warnings = Collections.synchronizedList(new ArrayList<>());
        ScannerException e = scanAgainst(Mode.GARBAGE, tmp.resolve("s"), warnings);
        assertPrintable(e.getMessage());
        assertTrue(warnings.size() <= WarningLimiter.SHOWN + 1, warnings.size() + " warning lines");
        for (String w : warnings) assertPrintable(w);
    }

    @Test
    void conflictingDuplicateStepsAreReported(@TempDir Path tmp) throws Exception {
        List<String> warnings = Collections.synchronizedList(new ArrayList<>());
        scanAgainst(Mode.CONFLICTING_STEPS, tmp.resolve("s"), warnings);
        assertTrue(warnings.stream().anyMatch(w -> w.contains("step 0: a second range profile that differs from the first; the first is kept")),
                warnings.toString());
        for (String w : warnings) assertPrintable(w);
    }
}
