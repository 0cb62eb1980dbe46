package org.facefit.scanner;

/**
 * Encodes frames of the scanner protocol (docs/scanner-protocol.md §2):
 * <pre>
 *   0xA5 | type (1) | seq (2, big-endian) | length (2, big-endian) | payload (length) | CRC-16 (2, big-endian)
 * </pre>
 * The CRC ({@link Crc16}) covers type, seq, length and payload — everything after the start byte.
 * Decoding is the job of {@link FrameDecoder}, which resynchronises after garbage.
 */
public final class FrameCodec {
    /** The start byte of every frame. */
    public static final int START = 0xA5;
    /** Header bytes: start, type, seq (2), length (2). */
    public static final int HEADER = 6;
    /** Bytes around the payload: header plus CRC. */
    public static final int OVERHEAD = HEADER + 2;
    /** The largest payload a frame may carry; a longer length field is a framing error. */
    public static final int MAX_PAYLOAD = 4096;

    private FrameCodec() {
    }

    /** The bytes of a frame. */
    public static byte[] encode(FrameType type, int seq, byte[] payload) {
        return encode(type.code(), seq, payload);
    }

    /** The bytes of a frame with a raw type byte. */
    public static byte[] encode(int typeCode, int seq, byte[] payload) {
        if (payload.length > MAX_PAYLOAD) throw new IllegalArgumentException("payload of " + payload.length + " bytes > " + MAX_PAYLOAD);
        byte[] out = new byte[OVERHEAD + payload.length];
        out[0] = (byte) START;
        out[1] = (byte) typeCode;
        out[2] = (byte) (seq >>> 8);
        out[3] = (byte) seq;
        out[4] = (byte) (payload.length >>> 8);
        out[5] = (byte) payload.length;
        System.arraycopy(payload, 0, out, HEADER, payload.length);
        int crc = Crc16.of(out, 1, HEADER - 1 + payload.length);
        out[HEADER + payload.length] = (byte) (crc >>> 8);
        out[HEADER + payload.length + 1] = (byte) crc;
        return out;
    }
}
