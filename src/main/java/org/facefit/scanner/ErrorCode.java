package org.facefit.scanner;

/** The error codes carried by NAK and ERROR frames (docs/scanner-protocol.md §5). */
public enum ErrorCode {
    NONE(0x00, "no error"),
    UNKNOWN_COMMAND(0x01, "unknown command type"),
    BAD_PAYLOAD(0x02, "command payload malformed"),
    BAD_PARAMETER(0x03, "parameter out of range"),
    BUSY(0x04, "scanner busy (a scan or homing is running)"),
    NOT_HOMED(0x05, "arm not homed"),
    MOTOR_STALL(0x10, "arm motor stalled"),
    LIMIT_SWITCH(0x11, "limit switch not found while homing"),
    LASER_FAULT(0x12, "range laser fault"),
    CAMERA_FAULT(0x13, "texture camera fault"),
    CANCELLED(0x20, "scan cancelled by the host"),
    INTERNAL(0x7F, "internal firmware error");

    private final int code;
    private final String meaning;

    ErrorCode(int code, String meaning) {
        this.code = code;
        this.meaning = meaning;
    }

    public int code() { return code; }

    public String meaning() { return meaning; }

    /** The code for a wire byte; unknown bytes map to {@link #INTERNAL}. */
    public static ErrorCode of(int code) {
        for (ErrorCode e : values()) if (e.code == (code & 0xFF)) return e;
        return INTERNAL;
    }
}
