package org.facefit.scanner;

import java.io.IOException;
import java.util.ArrayDeque;
import java.util.HashMap;
import java.util.Map;
import java.util.Random;

/**
 * A rotating-arm head scanner in software: it speaks the protocol of docs/scanner-protocol.md on a
 * {@link SerialLink} and measures a {@link ScanSubject} with {@link CylinderRasterizer}. Faults from a
 * {@link FaultPlan} are injected into what it sends. {@link #run()} serves until the link closes,
 * {@link #stop()} is called, or a planned disconnect happens.
 */
public final class ScannerSimulator implements Runnable {
    public static final String MODEL = "FaceFit SimScan 360";
    public static final String FIRMWARE = "1.0.0";
    public static final int MAX_STEPS = 3600;
    public static final int MAX_ROWS = 1024;

    private final SerialLink link;
    private final ScanSubject subject;
    private final FaultPlan faults;
    private final Random random;
    private final int stepDelayMs;
    private final FrameDecoder decoder;
    private final ArrayDeque<Frame> inbox = new ArrayDeque<>();
    private final Map<Long, CylindricalScan> cache = new HashMap<>();
    private final int maxSteps;
    private final boolean exitAfterScan;
    /** With exitAfterScan: how long the host must be quiet after a turn (its RESENDs done) before the simulator exits. */
    public static final int ONCE_IDLE_MS = 3000;
    private boolean scanned;
    private volatile boolean running = true;
    private int seq;
    private int state = Messages.Ident.IDLE;
    private boolean stalled;
    private boolean firstTurnDone;
    private boolean disconnected;
    private final byte[] readBuf = new byte[1024];

    /**
     * @param stepDelayMs time the arm takes per step (0 = as fast as the line allows)
     */
    public ScannerSimulator(SerialLink link, ScanSubject subject, FaultPlan faults, int stepDelayMs) {
        this(link, subject, faults, stepDelayMs, MAX_STEPS, false);
    }

    /**
     * @param maxSteps      the most steps per turn this scanner offers (reported in IDENT)
     * @param exitAfterScan return from {@link #run()} once a turn is done and the host has then been quiet for {@link #ONCE_IDLE_MS}
     */
    public ScannerSimulator(SerialLink link, ScanSubject subject, FaultPlan faults, int stepDelayMs, int maxSteps, boolean exitAfterScan) {
        this.maxSteps = maxSteps;
        this.exitAfterScan = exitAfterScan;
        this.link = link;
        this.subject = subject;
        this.faults = faults == null ? FaultPlan.NONE : faults;
        this.random = new Random(this.faults.seed());
        this.stepDelayMs = stepDelayMs;
        // A real scanner ignores line noise; the host retries.
        this.decoder = new FrameDecoder(FrameDecoder.Listener.queueing(inbox, error -> { }));
    }

    /** Asks {@link #run()} to return. */
    public void stop() {
        running = false;
    }

    /** True if the simulator closed its port because of a planned disconnect. */
    public boolean disconnected() {
        return disconnected;
    }

    /** The scan the simulator would send for this size (cached). */
    public synchronized CylindricalScan scanFor(int steps, int rows) {
        return cache.computeIfAbsent(((long) steps << 32) | rows, k -> subject.render(steps, rows));
    }

    private Messages.Ident ident() {
        return new Messages.Ident(MODEL, FIRMWARE, maxSteps, MAX_ROWS,
                Messages.CAP_RANGE | Messages.CAP_TEXTURE | Messages.CAP_RESEND, subject.yMinMm(), subject.yMaxMm(), state);
    }

    @Override
    public void run() {
        try {
            long lastCommand = System.nanoTime();
            while (running) {
                Frame f = poll(50);
                if (f != null) {
                    handle(f);
                    lastCommand = System.nanoTime();
                } else if (exitAfterScan && scanned && System.nanoTime() - lastCommand > ONCE_IDLE_MS * 1_000_000L) {
                    running = false;
                }
            }
        } catch (IOException e) {
            // the host side went away: stop serving
        } catch (Disconnect d) {
            disconnected = true;
        } finally {
            running = false;
        }
    }

    private static final class Disconnect extends RuntimeException {
        Disconnect() {
            super(null, null, false, false);
        }
    }

    private void handle(Frame f) throws IOException {
        FrameType t = f.type();
        if (t == null) {
            nak(f, ErrorCode.UNKNOWN_COMMAND);
            return;
        }
        try {
            switch (t) {
                case IDENTIFY -> send(FrameType.IDENT, ident().encode());
                case HOME -> home(f);
                case SCAN -> scan(f, Messages.ScanRequest.decode(f.payload()));
                case RESEND -> resend(f, Messages.ResendRequest.decode(f.payload()));
                case CANCEL -> send(FrameType.ACK, new Messages.Ack(f.seq(), f.typeCode()).encode());
                default -> nak(f, ErrorCode.UNKNOWN_COMMAND);
            }
        } catch (ProtocolException e) {
            nak(f, ErrorCode.BAD_PAYLOAD);
        }
    }

    private void home(Frame f) throws IOException {
        state = Messages.Ident.HOMING;
        send(FrameType.PROGRESS, new Messages.Progress(Messages.Progress.HOMING, 0, 1).encode());
        sleep(20);
        send(FrameType.PROGRESS, new Messages.Progress(Messages.Progress.HOMING, 1, 1).encode());
        state = Messages.Ident.IDLE;
        send(FrameType.ACK, new Messages.Ack(f.seq(), f.typeCode()).encode());
    }

    private boolean sizeOk(Frame f, int steps, int rows) throws IOException {
        if (steps < 1 || steps > maxSteps || rows < 1 || rows > MAX_ROWS) {
            nak(f, ErrorCode.BAD_PARAMETER);
            return false;
        }
        return true;
    }

    private void scan(Frame f, Messages.ScanRequest req) throws IOException {
        if (!sizeOk(f, req.steps(), req.rows())) return;
        send(FrameType.ACK, new Messages.Ack(f.seq(), f.typeCode()).encode());
        state = Messages.Ident.SCANNING;
        CylindricalScan scan = scanFor(req.steps(), req.rows());
        int sent = 0;
        for (int s = 0; s < req.steps(); s++) {
            if (!firstTurnDone && s == faults.disconnectAtStep()) {
                link.close();
                throw new Disconnect();
            }
            if (!stalled && s == faults.stallAtStep()) {
                stalled = true;
                sleep(faults.stallMs());
            }
            if (stepDelayMs > 0) sleep(stepDelayMs);
            // Between steps, look for commands (CANCEL, or IDENTIFY as a status probe).
            Frame c;
            while ((c = poll(0)) != null) {
                if (c.type() == FrameType.CANCEL) {
                    state = Messages.Ident.IDLE;
                    firstTurnDone = true;
                    send(FrameType.ACK, new Messages.Ack(c.seq(), c.typeCode()).encode());
                    return;
                } else if (c.type() == FrameType.IDENTIFY) {
                    send(FrameType.IDENT, ident().encode());
                } else {
                    nak(c, ErrorCode.BUSY);
                }
            }
            send(FrameType.RANGE_PROFILE, scan.profile(s).encode());
            send(FrameType.TEXTURE_STRIP, scan.strip(s).encode());
            send(FrameType.PROGRESS, new Messages.Progress(Messages.Progress.SCANNING, s + 1, req.steps()).encode());
            sent++;
        }
        firstTurnDone = true;
        state = Messages.Ident.IDLE;
        send(FrameType.SCAN_DONE, new Messages.ScanDone(req.steps(), sent).encode());
        scanned = true;
    }

    private void resend(Frame f, Messages.ResendRequest req) throws IOException {
        if (!sizeOk(f, req.steps(), req.rows())) return;
        if (req.step() >= req.steps()) {
            nak(f, ErrorCode.BAD_PARAMETER);
            return;
        }
        CylindricalScan scan = scanFor(req.steps(), req.rows());
        send(FrameType.RANGE_PROFILE, scan.profile(req.step()).encode());
        send(FrameType.TEXTURE_STRIP, scan.strip(req.step()).encode());
    }

    private void nak(Frame f, ErrorCode code) throws IOException {
        send(FrameType.NAK, new Messages.Nak(f.seq(), f.typeCode(), code).encode());
    }

    private void send(FrameType type, byte[] payload) throws IOException {
        byte[] frame = FrameCodec.encode(type, seq, payload);
        seq = (seq + 1) & 0xFFFF;
        if (faults.garbageRate() > 0 && random.nextDouble() < faults.garbageRate()) {
            byte[] g = new byte[1 + random.nextInt(16)];
            random.nextBytes(g);
            link.write(g, 0, g.length);
        }
        if (faults.crcRate() > 0 && random.nextDouble() < faults.crcRate()) {
            frame[frame.length - 1] ^= (byte) (1 + random.nextInt(255));
        }
        if (faults.dropRate() > 0 && random.nextDouble() < faults.dropRate()) {
            int drop = random.nextInt(frame.length);
            byte[] shorter = new byte[frame.length - 1];
            System.arraycopy(frame, 0, shorter, 0, drop);
            System.arraycopy(frame, drop + 1, shorter, drop, frame.length - drop - 1);
            frame = shorter;
        }
        link.write(frame, 0, frame.length);
    }

    private Frame poll(int timeoutMs) throws IOException {
        if (inbox.isEmpty()) {
            int n = link.read(readBuf, 0, readBuf.length, Math.max(1, timeoutMs));
            if (n > 0) decoder.feed(readBuf, 0, n);
            else if (decoder.pending() > 0) decoder.flushStale();
        }
        return inbox.poll();
    }

    private static void sleep(int ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
