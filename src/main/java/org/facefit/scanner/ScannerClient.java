package org.facefit.scanner;

import java.io.IOException;

import static org.facefit.scanner.ScannerLine.now;

/**
 * The host side of the scanner protocol (docs/scanner-protocol.md): a small state machine
 * <pre>
 *   IDLE → IDENTIFYING → HOMING → SCANNING → RESENDING → DONE
 *                                     ↘ FAILED / CANCELLED (the partial scan stays on disk)
 * </pre>
 * Calling order: 1. {@link #identify()} 2. {@link #home()} 3. {@link #scan(ScanStore)} for a new scan or
 * {@link #resume(ScanStore)} for a partial one. {@link #cancel()} may be called from any thread.
 * Every step is written to the {@link ScanStore} the moment both its frames have arrived; steps lost
 * to line noise are asked for again with RESEND after the arm's turn.
 */
public final class ScannerClient {
    public enum State { IDLE, IDENTIFYING, HOMING, SCANNING, RESENDING, DONE, FAILED, CANCELLED }

    /**
     * Timeouts and retries.
     *
     * @param replyTimeoutMs  how long to wait for the answer to a command (IDENT, ACK, a resent step)
     * @param homeTimeoutMs   how long homing may take
     * @param silenceTimeoutMs how long the scanner may be silent during a scan before the scan fails
     * @param retries         how many times a command (or a step's RESEND) is tried again
     * @param stepDeadlineMs  the longest wait for the next step to be complete, whatever the scanner sends meanwhile
     *                        (progress, parts of steps, steps already stored): a scanner that keeps talking but
     *                        finishes no step fails after this; in a RESEND, the longest time one try may take
     * @param scanDeadlineMs  the longest a whole scan (or resume) may take, resends included
     */
    public record Config(int replyTimeoutMs, int homeTimeoutMs, int silenceTimeoutMs, int retries, int stepDeadlineMs,
                         int scanDeadlineMs) {
        /** The step deadline when none is given: this many silence timeouts. */
        public static final int STEP_DEADLINE_SILENCES = 10;
        /** The scan deadline when none is given, ms. */
        public static final int DEFAULT_SCAN_DEADLINE_MS = 600_000;
        public static final Config DEFAULT = new Config(1000, 15000, 3000, 3);

        public Config {
            if (stepDeadlineMs <= 0 || scanDeadlineMs <= 0) throw new IllegalArgumentException("deadlines must be positive");
        }

        /** With the default deadlines: {@value #STEP_DEADLINE_SILENCES} silence timeouts per step, 10 minutes per scan. */
        public Config(int replyTimeoutMs, int homeTimeoutMs, int silenceTimeoutMs, int retries) {
            this(replyTimeoutMs, homeTimeoutMs, silenceTimeoutMs, retries, STEP_DEADLINE_SILENCES * silenceTimeoutMs,
                    DEFAULT_SCAN_DEADLINE_MS);
        }
    }

    /** What a scan ended with. */
    public record Result(State state, int steps, int complete, int resent, long badFrames, long garbageBytes) {
    }

    private final SerialLink link;
    private final Config config;
    private final ScanListener listener;
    private final WarningLimiter limiter;
    private final ScannerLine line;
    private final FrameDecoder decoder;
    private final StepFrames steps;
    private volatile State state = State.IDLE;
    private volatile boolean cancelRequested;
    private Messages.Ident ident;
    private int resent;
    private long lastProgress = -1;

    public ScannerClient(SerialLink link, Config config, ScanListener listener) {
        this.link = link;
        this.config = config;
        this.limiter = new WarningLimiter(listener == null ? ScanListener.NONE : listener);
        this.listener = limiter;
        this.line = new ScannerLine(link, limiter, () -> cancelRequested, this::fail);
        this.decoder = line.decoder();
        this.steps = new StepFrames(line, limiter, this::fail);
    }

    public State state() {
        return state;
    }

    /** The scanner's identity (after {@link #identify()}). */
    public Messages.Ident ident() {
        return ident;
    }

    /** The decoder, for its error counters. */
    public FrameDecoder decoder() {
        return decoder;
    }

    /** Asks the scanner to stop; a running {@link #scan}/{@link #resume} returns CANCELLED soon after. */
    public void cancel() {
        cancelRequested = true;
    }

    /** IDENTIFY → IDENT, retried on timeout. */
    public Messages.Ident identify() throws ScannerException {
        setState(State.IDENTIFYING);
        for (int attempt = 0; attempt <= config.retries(); attempt++) {
            int s = line.send(FrameType.IDENTIFY, new byte[0]);
            long deadline = now() + config.replyTimeoutMs();
            Frame f;
            while ((f = line.next(deadline)) != null) {
                if (f.type() == FrameType.IDENT) {
                    try {
                        ident = Messages.Ident.decode(f.payload());
                        return ident;
                    } catch (ProtocolException e) {
                        line.warn(f, e.getMessage());
                    }
                } else if (f.type() == FrameType.NAK) {
                    failNak(f, s);
                }
            }
            if (attempt < config.retries()) listener.warning(link.name() + ": no IDENT within " + config.replyTimeoutMs()
                    + " ms, asking again");
        }
        throw fail("no answer to IDENTIFY after " + (config.retries() + 1) + " tries of " + config.replyTimeoutMs()
                + " ms" + line.lastErrorSuffix() + " (is the scanner on, the port and baud rate right?)");
    }

    /**
     * HOME → (PROGRESS …) ACK when the arm is at its home position. While waiting, a quiet line is
     * probed with IDENTIFY: an idle scanner that reported homing complete has lost its ACK (done);
     * an idle scanner that never reported homing has lost the HOME command (send it again).
     */
    public void home() throws ScannerException {
        setState(State.HOMING);
        for (int attempt = 0; attempt <= config.retries(); attempt++) {
            int s = line.send(FrameType.HOME, new byte[0]);
            long deadline = now() + config.homeTimeoutMs();
            boolean homedReported = false, progressSeen = false;
            boolean retry = false;
            while (!retry && now() < deadline) {
                Frame f = line.next(Math.min(deadline, now() + config.replyTimeoutMs()));
                if (f == null) {
                    line.send(FrameType.IDENTIFY, new byte[0]);
                    continue;
                }
                FrameType t = f.type();
                if (t == FrameType.ACK && ackOf(f, s)) return;
                if (t == FrameType.NAK) failNak(f, s);
                if (t == FrameType.ERROR) failError(f);
                if (t == FrameType.PROGRESS) {
                    try {
                        Messages.Progress p = Messages.Progress.decode(f.payload());
                        if (p.phase() == Messages.Progress.HOMING) {
                            progressSeen = true;
                            homedReported |= p.done() >= p.total();
                        }
                    } catch (ProtocolException e) {
                        line.warn(f, e.getMessage());
                    }
                }
                if (t == FrameType.IDENT) {
                    try {
                        if (Messages.Ident.decode(f.payload()).state() == Messages.Ident.IDLE) {
                            if (homedReported) {
                                listener.warning(link.name() + ": the ACK of HOME was lost, but the scanner reports homing done");
                                return;
                            }
                            if (!progressSeen) retry = true; // HOME never arrived
                        }
                    } catch (ProtocolException e) {
                        line.warn(f, e.getMessage());
                    }
                }
            }
            if (attempt < config.retries()) listener.warning(link.name() + ": homing not confirmed, sending HOME again");
        }
        throw fail("homing did not finish within " + config.homeTimeoutMs() + " ms (" + (config.retries() + 1) + " tries)"
                + line.lastErrorSuffix());
    }

    /** A full 360° scan into a new store, then RESEND for any steps lost on the way. */
    public Result scan(ScanStore store) throws ScannerException {
        setState(State.SCANNING);
        long scanEnd = now() + config.scanDeadlineMs();
        Messages.ScanRequest req = new Messages.ScanRequest(store.steps(), store.rows());
        boolean accepted = false;
        for (int attempt = 0; attempt <= config.retries() && !accepted; attempt++) {
            int s = line.send(FrameType.SCAN, req.encode());
            long deadline = now() + config.replyTimeoutMs();
            Frame f;
            while (!accepted && (f = line.next(deadline)) != null) {
                FrameType t = f.type();
                if (t == FrameType.ACK && ackOf(f, s)) accepted = true;
                else if (t == FrameType.NAK) {
                    // A BUSY answer to a repeated SCAN means the first one was accepted and its ACK lost.
                    if (attempt > 0 && nakCode(f) == ErrorCode.BUSY) accepted = true;
                    else failNak(f, s);
                } else if (t == FrameType.RANGE_PROFILE || t == FrameType.TEXTURE_STRIP) {
                    accepted = true;
                    steps.store(f, store);
                }
            }
        }
        if (!accepted) throw fail("the scanner did not accept SCAN within " + config.replyTimeoutMs() + " ms" + line.lastErrorSuffix());
        // The turn: store every step; when the line goes quiet, probe with IDENTIFY (its state byte
        // tells a lost SCAN_DONE from a stalled arm); fail after silenceTimeoutMs without a step.
        long lastStep = now(), lastNewStep = lastStep;
        int complete = store.completeCount();
        while (true) {
            if (cancelRequested) return cancelScan(store);
            Frame f = line.next(now() + config.replyTimeoutMs());
            if (f == null && cancelRequested) return cancelScan(store);
            checkScanDeadline(store, scanEnd);
            if (now() - lastNewStep >= config.stepDeadlineMs()) {
                throw fail("no step completed for " + config.stepDeadlineMs() + " ms (step deadline; the scanner keeps sending "
                        + "but finishes no step) after " + decoder.frameCount() + " frame(s)" + line.lastErrorSuffix() + "; "
                        + store.completeCount() + " of " + store.steps() + " steps kept in " + store.dir() + " (resume it)");
            }
            if (now() - lastStep >= config.silenceTimeoutMs()) {
                // checked whatever arrives: frames that bring no step (repeated PROGRESS, garbage) are a stall too
                throw fail("no scan step for " + config.silenceTimeoutMs() + " ms (scanner silent or stalled) after "
                        + decoder.frameCount() + " frame(s), byte " + decoder.bytesReceived() + line.lastErrorSuffix()
                        + "; " + store.completeCount() + " of " + store.steps() + " steps kept in " + store.dir() + " (resume it)");
            }
            if (f == null) {
                line.send(FrameType.IDENTIFY, new byte[0]);
                continue;
            }
            FrameType t = f.type();
            if (t == FrameType.SCAN_DONE) break;
            if (t == FrameType.ERROR) failError(f);
            if (t == FrameType.IDENT) {
                try {
                    if (Messages.Ident.decode(f.payload()).state() == Messages.Ident.IDLE) {
                        listener.warning(link.name() + ": the scanner is idle but its SCAN_DONE never arrived; checking for missing steps");
                        break;
                    }
                } catch (ProtocolException e) {
                    line.warn(f, e.getMessage());
                }
            }
            if (t == FrameType.PROGRESS && advances(f)) lastStep = now();
            if (t == FrameType.RANGE_PROFILE || t == FrameType.TEXTURE_STRIP) {
                lastStep = now();
                steps.store(f, store);
                int c = store.completeCount();
                if (c > complete) {
                    complete = c;
                    lastNewStep = lastStep;
                }
            }
        }
        return resendMissing(store, scanEnd);
    }

    private void checkScanDeadline(ScanStore store, long scanEnd) throws ScannerException {
        if (now() < scanEnd) return;
        throw fail("the scan did not finish within " + config.scanDeadlineMs() + " ms (scan deadline) after " + decoder.frameCount()
                + " frame(s)" + line.lastErrorSuffix() + "; " + store.completeCount() + " of " + store.steps() + " steps kept in "
                + store.dir() + " (resume it)");
    }

    /**
     * Whether a PROGRESS frame reports more done than any before it in this scan: a scanner that
     * repeats the same progress without end is stalled, and does not hold off the silence timeout.
     */
    private boolean advances(Frame f) {
        try {
            Messages.Progress p = Messages.Progress.decode(f.payload());
            long key = (long) p.phase() << 32 | p.done();
            if (key <= lastProgress) return false;
            lastProgress = key;
            return true;
        } catch (ProtocolException e) {
            line.warn(f, e.getMessage());
            return false;
        }
    }

    /** Resumes a partial scan: asks the scanner for each missing step (RESEND), nothing else. */
    public Result resume(ScanStore store) throws ScannerException {
        return resendMissing(store, now() + config.scanDeadlineMs());
    }

    private Result resendMissing(ScanStore store, long scanEnd) throws ScannerException {
        setState(State.RESENDING);
        for (int step : store.missingSteps()) {
            boolean got = false;
            for (int attempt = 0; attempt <= config.retries() && !got; attempt++) {
                if (cancelRequested) return cancelScan(store);
                int s = line.send(FrameType.RESEND, new Messages.ResendRequest(store.steps(), store.rows(), step).encode());
                resent++;
                long tryEnd = Math.min(scanEnd, now() + config.stepDeadlineMs());
                long deadline = Math.min(tryEnd, now() + config.replyTimeoutMs());
                Frame f;
                while (!store.isComplete(step) && (f = line.next(deadline)) != null) {
                    FrameType t = f.type();
                    if (t == FrameType.NAK) failNak(f, s);
                    if (t == FrameType.ERROR) failError(f);
                    if (t == FrameType.RANGE_PROFILE || t == FrameType.TEXTURE_STRIP) {
                        steps.store(f, store);
                        deadline = Math.min(tryEnd, now() + config.replyTimeoutMs());
                    }
                }
                if (!store.isComplete(step)) checkScanDeadline(store, scanEnd);
                got = store.isComplete(step);
                if (!got) listener.warning(link.name() + ": step " + step + " not received after RESEND (try " + (attempt + 1) + ")");
            }
            if (!got) {
                throw fail("step " + step + " still missing after " + (config.retries() + 1) + " RESEND tries" + line.lastErrorSuffix()
                        + "; " + store.completeCount() + " of " + store.steps() + " steps kept in " + store.dir() + " (resume it)");
            }
        }
        try {
            store.markStatus(ScanStore.Status.COMPLETE);
        } catch (IOException e) {
            throw fail("cannot write the manifest of " + store.dir() + ": " + e.getMessage());
        }
        setState(State.DONE);
        return result(State.DONE, store);
    }

    private Result cancelScan(ScanStore store) throws ScannerException {
        int s = line.send(FrameType.CANCEL, new byte[0]);
        long deadline = now() + config.replyTimeoutMs();
        Frame f;
        while ((f = line.next(deadline)) != null) {
            if (f.type() == FrameType.ACK && ackOf(f, s)) break;
            if (f.type() == FrameType.RANGE_PROFILE || f.type() == FrameType.TEXTURE_STRIP) steps.store(f, store);
        }
        setState(State.CANCELLED);
        return result(State.CANCELLED, store);
    }

    private Result result(State st, ScanStore store) {
        limiter.summary();
        return new Result(st, store.steps(), store.completeCount(), resent,
                decoder.badCrcCount() + decoder.badLengthCount() + decoder.truncatedCount(), decoder.garbageBytes());
    }

    private boolean ackOf(Frame f, int s) {
        try {
            return Messages.Ack.decode(f.payload()).seq() == s;
        } catch (ProtocolException e) {
            line.warn(f, e.getMessage());
            return false;
        }
    }

    private ErrorCode nakCode(Frame f) {
        try {
            return Messages.Nak.decode(f.payload()).code();
        } catch (ProtocolException e) {
            return ErrorCode.INTERNAL;
        }
    }

    private void failNak(Frame f, int s) throws ScannerException {
        try {
            Messages.Nak n = Messages.Nak.decode(f.payload());
            if (n.seq() != s) return; // a late answer to an earlier try
            FrameType t = FrameType.of(n.type());
            throw fail("scanner refused " + (t == null ? "command" : t.name()) + ": " + n.code().meaning()
                    + String.format(" (code 0x%02X, frame %d at byte %d)", n.code().code(), f.frameNumber(), f.streamOffset()));
        } catch (ProtocolException e) {
            line.warn(f, e.getMessage());
        }
    }

    private void failError(Frame f) throws ScannerException {
        try {
            Messages.ErrorReport e = Messages.ErrorReport.decode(f.payload());
            throw fail("scanner error: " + ScannerText.sanitize(e.text()) + String.format(" (code 0x%02X %s)", e.code().code(), e.code().meaning()));
        } catch (ProtocolException e) {
            throw fail("scanner sent an unreadable ERROR frame " + f.frameNumber() + " at byte " + f.streamOffset());
        }
    }

    private ScannerException fail(String msg) {
        limiter.summary();
        setState(State.FAILED);
        return new ScannerException(link.name() + ": " + msg);
    }

    private void setState(State s) {
        state = s;
        listener.stateChanged(s);
    }

}
