package org.facefit.scanner;

/**
 * One decoded frame: its type byte, sequence number (0–65535) and payload. {@code typeCode} is kept
 * as the raw byte so that a frame with a valid checksum but an unknown type can still be reported.
 *
 * @param typeCode    the type byte (see {@link FrameType})
 * @param seq         the sender's sequence number
 * @param payload     the payload bytes (0 to {@link FrameCodec#MAX_PAYLOAD})
 * @param streamOffset the byte offset of the frame's start byte in the received stream (−1 when encoded locally)
 * @param frameNumber the running number of good frames received on this stream (0-based; −1 when encoded locally)
 */
public record Frame(int typeCode, int seq, byte[] payload, long streamOffset, long frameNumber) {
    public Frame(FrameType type, int seq, byte[] payload) {
        this(type.code(), seq, payload, -1, -1);
    }

    /** The type, or null if the type byte is unknown. */
    public FrameType type() {
        return FrameType.of(typeCode);
    }

    @Override
    public String toString() {
        FrameType t = type();
        return (t != null ? t.name() : String.format("type 0x%02X", typeCode)) + " seq " + seq + " (" + payload.length + " bytes)";
    }
}
