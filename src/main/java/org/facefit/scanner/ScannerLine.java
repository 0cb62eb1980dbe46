package org.facefit.scanner;

import java.io.IOException;
import java.util.ArrayDeque;
import java.util.function.BooleanSupplier;
import java.util.function.Function;

/**
 * The host's end of the serial line: numbered commands out, decoded frames in (docs/scanner-protocol.md),
 * with warnings for line errors, lost frames (gaps in the scanner's sequence numbers) and unknown frame types.
 */
final class ScannerLine {
    private static final int POLL_MS = 20;
    private static final int IDLE_FLUSH_MS = 60;

    private final SerialLink link;
    private final ScanListener listener;
    private final BooleanSupplier cancelled;
    private final Function<String, ScannerException> fail;
    private final FrameDecoder decoder;
    private final ArrayDeque<Frame> inbox = new ArrayDeque<>();
    private final byte[] readBuf = new byte[4096];
    private int seq;
    private int lastScannerSeq = -1;
    private DecodeError lastError;

    /**
     * @param cancelled polled while waiting: once true, {@link #next} returns null
     * @param fail      makes the exception for a broken line (and moves the client to FAILED)
     */
    ScannerLine(SerialLink link, ScanListener listener, BooleanSupplier cancelled, Function<String, ScannerException> fail) {
        this.link = link;
        this.listener = listener;
        this.cancelled = cancelled;
        this.fail = fail;
        this.decoder = new FrameDecoder(FrameDecoder.Listener.queueing(inbox, error -> {
            lastError = error;
            listener.warning(link.name() + ": " + error.message());
        }));
    }

    FrameDecoder decoder() {
        return decoder;
    }

    void warn(Frame f, String msg) {
        listener.warning(link.name() + ": frame " + f.frameNumber() + " at byte " + f.streamOffset() + ": " + msg);
    }

    String lastErrorSuffix() {
        return lastError == null ? "" : "; last line error: " + lastError.message();
    }

    /** Sends one command; returns its sequence number. */
    int send(FrameType type, byte[] payload) throws ScannerException {
        int s = seq;
        seq = (seq + 1) & 0xFFFF;
        byte[] bytes = FrameCodec.encode(type, s, payload);
        try {
            link.write(bytes, 0, bytes.length);
        } catch (IOException e) {
            throw fail.apply(e.getMessage());
        }
        return s;
    }

    /** The next good frame, or null at the deadline (or on cancel). */
    Frame next(long deadline) throws ScannerException {
        long idleSince = now();
        while (inbox.isEmpty()) {
            long left = deadline - now();
            if (left <= 0 || cancelled.getAsBoolean()) return null;
            int n;
            try {
                n = link.read(readBuf, 0, readBuf.length, (int) Math.min(POLL_MS, left));
            } catch (IOException e) {
                throw fail.apply(e.getMessage() + " after " + decoder.frameCount() + " frame(s), byte " + decoder.bytesReceived());
            }
            if (n > 0) {
                decoder.feed(readBuf, 0, n);
                idleSince = now();
            } else if (decoder.pending() > 0 && now() - idleSince >= IDLE_FLUSH_MS) {
                decoder.flushStale();
                idleSince = now();
            }
        }
        Frame f = inbox.poll();
        if (lastScannerSeq >= 0) {
            int gap = (f.seq() - lastScannerSeq - 1) & 0xFFFF;
            if (gap != 0 && gap < 0x8000) {
                listener.warning(link.name() + ": " + gap + " frame(s) lost before frame " + f.frameNumber()
                        + " at byte " + f.streamOffset() + " (scanner seq " + lastScannerSeq + " -> " + f.seq() + ")");
            }
        }
        lastScannerSeq = f.seq();
        if (f.type() == null) {
            warn(f, String.format("unknown frame type 0x%02X, ignored", f.typeCode()));
            return next(deadline);
        }
        return f;
    }

    static long now() {
        return System.nanoTime() / 1_000_000;
    }
}
