package org.facefit.scanner;

import java.util.Arrays;
import java.util.Queue;
import java.util.function.Consumer;

/**
 * Turns a received byte stream into {@link Frame}s (docs/scanner-protocol.md §2.2). It never throws
 * on bad input: garbage before a start byte, an impossible length or a bad CRC is reported to the
 * {@link Listener} as a {@link DecodeError}, counted, and decoding resynchronises by searching for
 * the next start byte <em>one byte after</em> the rejected one (so a frame hidden inside a damaged
 * one is still found).
 *
 * <p>Calling order: {@link #feed} with each chunk read from the link; {@link #flushStale()} when the
 * line has been idle for a while (a frame whose bytes were dropped would otherwise wait forever for
 * its missing tail and hide the frames behind it).
 */
public final class FrameDecoder {
    /** Receives decoded frames and framing errors, in stream order. */
    public interface Listener {
        void onFrame(Frame frame);

        void onError(DecodeError error);

        /** A listener that adds every frame to {@code inbox} and hands each decoding error to {@code onError}. */
        static Listener queueing(Queue<Frame> inbox, Consumer<DecodeError> onError) {
            return new Listener() {
                @Override
                public void onFrame(Frame frame) {
                    inbox.add(frame);
                }

                @Override
                public void onError(DecodeError error) {
                    onError.accept(error);
                }
            };
        }
    }

    private final Listener listener;
    private byte[] buf = new byte[2 * (FrameCodec.MAX_PAYLOAD + FrameCodec.OVERHEAD)];
    private int start;
    private int end;
    /** Stream offset of buf[start]. */
    private long offset;
    private long frames;
    private long garbageBytes;
    private long badCrc;
    private long badLength;
    private long truncated;
    /** A run of garbage being collected: its start offset and length. */
    private long garbageAt = -1;
    private int garbageLen;

    public FrameDecoder(Listener listener) {
        this.listener = listener;
    }

    /** Feeds {@code len} received bytes. */
    public void feed(byte[] data, int off, int len) {
        ensure(len);
        System.arraycopy(data, off, buf, end, len);
        end += len;
        scan(false);
    }

    /** Drops an incomplete frame at the head of the buffer (reported as TRUNCATED) and rescans the rest. */
    public void flushStale() {
        scan(true);
        flushGarbage();
    }

    private void scan(boolean idle) {
        while (start < end) {
            if ((buf[start] & 0xFF) != FrameCodec.START) {
                skipGarbage(1);
                continue;
            }
            int avail = end - start;
            if (avail < FrameCodec.HEADER) {
                if (idle) {
                    reject(DecodeError.Kind.TRUNCATED, "only " + avail + " of " + FrameCodec.HEADER + " header bytes");
                    idle = false; // rescan the rest once
                    continue;
                }
                return;
            }
            int len = ((buf[start + 4] & 0xFF) << 8) | (buf[start + 5] & 0xFF);
            if (len > FrameCodec.MAX_PAYLOAD) {
                reject(DecodeError.Kind.BAD_LENGTH, "length " + len + " > " + FrameCodec.MAX_PAYLOAD);
                continue;
            }
            int total = FrameCodec.OVERHEAD + len;
            if (avail < total) {
                if (idle) {
                    reject(DecodeError.Kind.TRUNCATED, "only " + avail + " of " + total + " bytes");
                    idle = false;
                    continue;
                }
                return;
            }
            int want = ((buf[start + total - 2] & 0xFF) << 8) | (buf[start + total - 1] & 0xFF);
            int got = Crc16.of(buf, start + 1, total - 3);
            if (want != got) {
                reject(DecodeError.Kind.BAD_CRC, String.format("frame says 0x%04X, bytes give 0x%04X", want, got));
                continue;
            }
            flushGarbage();
            int type = buf[start + 1] & 0xFF;
            int seq = ((buf[start + 2] & 0xFF) << 8) | (buf[start + 3] & 0xFF);
            byte[] payload = Arrays.copyOfRange(buf, start + FrameCodec.HEADER, start + FrameCodec.HEADER + len);
            Frame f = new Frame(type, seq, payload, offset, frames);
            frames++;
            start += total;
            offset += total;
            listener.onFrame(f);
        }
        if (start == end) {
            start = 0;
            end = 0;
        }
    }

    private void skipGarbage(int n) {
        if (garbageAt < 0) garbageAt = offset;
        garbageLen += n;
        garbageBytes += n;
        start += n;
        offset += n;
    }

    private void flushGarbage() {
        if (garbageAt >= 0) {
            listener.onError(new DecodeError(DecodeError.Kind.GARBAGE, garbageAt, garbageLen, frames, ""));
            garbageAt = -1;
            garbageLen = 0;
        }
    }

    private void reject(DecodeError.Kind kind, String detail) {
        flushGarbage();
        switch (kind) {
            case BAD_CRC -> badCrc++;
            case BAD_LENGTH -> badLength++;
            case TRUNCATED -> truncated++;
            default -> { }
        }
        listener.onError(new DecodeError(kind, offset, 1, frames, detail));
        // Resynchronise: skip only the start byte, the rest may hold a good frame.
        start++;
        offset++;
    }

    private void ensure(int more) {
        if (end + more <= buf.length) return;
        if (start > 0) {
            System.arraycopy(buf, start, buf, 0, end - start);
            end -= start;
            start = 0;
        }
        if (end + more > buf.length) buf = Arrays.copyOf(buf, Math.max(buf.length * 2, end + more));
    }

    /** Good frames decoded so far. */
    public long frameCount() { return frames; }
    /** Bytes skipped outside any frame. */
    public long garbageBytes() { return garbageBytes; }
    /** Frames rejected for a bad CRC. */
    public long badCrcCount() { return badCrc; }
    /** Start bytes rejected for an impossible length. */
    public long badLengthCount() { return badLength; }
    /** Frames dropped as incomplete on {@link #flushStale()}. */
    public long truncatedCount() { return truncated; }
    /** Bytes received so far (the stream offset of the next byte). */
    public long bytesReceived() { return offset + (end - start); }
    /** Bytes held waiting for the rest of a frame. */
    public int pending() { return end - start; }
}
