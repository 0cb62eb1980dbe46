package org.facefit.scanner;

/**
 * The frame types of the scanner protocol (docs/scanner-protocol.md §3). Commands go from the host
 * to the scanner (high bit clear), responses from the scanner to the host (high bit set).
 */
public enum FrameType {
    IDENTIFY(0x01), HOME(0x02), SCAN(0x03), CANCEL(0x04), RESEND(0x05),
    IDENT(0x81), ACK(0x82), NAK(0x83), PROGRESS(0x84), RANGE_PROFILE(0x85), TEXTURE_STRIP(0x86),
    SCAN_DONE(0x87), ERROR(0x88);

    private final int code;

    FrameType(int code) {
        this.code = code;
    }

    /** The type byte on the wire. */
    public int code() {
        return code;
    }

    /** The type for a wire byte, or null if the byte names no type. */
    public static FrameType of(int code) {
        for (FrameType t : values()) if (t.code == (code & 0xFF)) return t;
        return null;
    }

    public boolean isCommand() {
        return (code & 0x80) == 0;
    }
}
