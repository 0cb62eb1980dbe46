package org.facefit.scanner;

/**
 * A framing problem found by {@link FrameDecoder}: what went wrong, where in the received byte
 * stream, and after how many good frames — enough for a one-line message to the operator.
 *
 * @param kind         the kind of problem
 * @param streamOffset byte offset (0-based) in the received stream where the bad bytes start
 * @param byteCount    how many bytes were skipped because of it
 * @param framesBefore how many good frames had been received before it
 * @param detail       a short human-readable detail
 */
public record DecodeError(Kind kind, long streamOffset, int byteCount, long framesBefore, String detail) {
    public enum Kind {
        /** Bytes before a start byte that belong to no frame. */
        GARBAGE,
        /** A start byte followed by a length above {@link FrameCodec#MAX_PAYLOAD}. */
        BAD_LENGTH,
        /** A complete frame whose CRC does not match. */
        BAD_CRC,
        /** A frame that began but never completed before the line went idle. */
        TRUNCATED
    }

    /** One line, e.g. "bad CRC at byte 1234 (after frame 17): got 0x1234, expected 0xBEEF". */
    public String message() {
        String what = switch (kind) {
            case GARBAGE -> byteCount + " byte(s) of garbage";
            case BAD_LENGTH -> "bad frame length";
            case BAD_CRC -> "bad CRC";
            case TRUNCATED -> "truncated frame";
        };
        return what + " at byte " + streamOffset + " (after frame " + framesBefore + ")" + (detail.isEmpty() ? "" : ": " + detail);
    }
}
