package org.facefit.scanner;

import java.nio.BufferUnderflowException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;

/**
 * The payloads of the scanner protocol (docs/scanner-protocol.md §3–4), each a record with
 * {@code encode()} and a static {@code decode(byte[])}. All integers are big-endian and unsigned
 * unless noted; strings are one length byte then UTF-8.
 */
public final class Messages {
    /** Radius unit on the wire: 1 count = 0.01 mm. */
    public static final double RADIUS_UNIT_MM = 0.01;
    /** Vertical extent unit on the wire: 1 count = 1 µm (signed 32-bit). */
    public static final double Y_UNIT_MM = 0.001;

    /** Capability bits of {@link Ident#capabilities()}. */
    public static final int CAP_RANGE = 1, CAP_TEXTURE = 2, CAP_RESEND = 4;

    private Messages() {
    }

    /**
     * IDENT: model, firmware, limits, capabilities, the vertical extent of the scanned cylinder and the
     * scanner's state (so that IDENTIFY doubles as a status probe during a scan).
     */
    public record Ident(String model, String firmware, int maxSteps, int maxRows, int capabilities, double yMinMm,
            double yMaxMm, int state) {
        public static final int IDLE = 0, HOMING = 1, SCANNING = 2;

        public byte[] encode() {
            byte[] m = model.getBytes(StandardCharsets.UTF_8), f = firmware.getBytes(StandardCharsets.UTF_8);
            ByteBuffer b = ByteBuffer.allocate(2 + Math.min(255, m.length) + Math.min(255, f.length) + 14);
            putString(b, m);
            putString(b, f);
            b.putShort((short) maxSteps).putShort((short) maxRows).put((byte) capabilities);
            b.putInt((int) Math.round(yMinMm / Y_UNIT_MM)).putInt((int) Math.round(yMaxMm / Y_UNIT_MM));
            b.put((byte) state);
            return b.array();
        }

        public Ident withState(int s) {
            return new Ident(model, firmware, maxSteps, maxRows, capabilities, yMinMm, yMaxMm, s);
        }

        public static Ident decode(byte[] p) throws ProtocolException {
            ByteBuffer b = wrap(p);
            try {
                Ident id = new Ident(getString(b), getString(b), u16(b), u16(b), b.get() & 0xFF, b.getInt() * Y_UNIT_MM,
                        b.getInt() * Y_UNIT_MM, b.get() & 0xFF);
                end(b, "IDENT");
                return id;
            } catch (BufferUnderflowException e) {
                throw new ProtocolException("IDENT payload too short (" + p.length + " bytes)");
            }
        }
    }

    /** SCAN: {@code steps} positions over 360° (step s at θ = 360°·s/steps), {@code rows} samples per column. */
    public record ScanRequest(int steps, int rows) {
        public byte[] encode() {
            return ByteBuffer.allocate(4).putShort((short) steps).putShort((short) rows).array();
        }

        public static ScanRequest decode(byte[] p) throws ProtocolException {
            if (p.length != 4) throw new ProtocolException("SCAN payload must be 4 bytes, got " + p.length);
            ByteBuffer b = wrap(p);
            return new ScanRequest(u16(b), u16(b));
        }
    }

    /** RESEND: measure and send step {@code step} of a scan of {@code steps} × {@code rows} again. */
    public record ResendRequest(int steps, int rows, int step) {
        public byte[] encode() {
            return ByteBuffer.allocate(6).putShort((short) steps).putShort((short) rows).putShort((short) step).array();
        }

        public static ResendRequest decode(byte[] p) throws ProtocolException {
            if (p.length != 6) throw new ProtocolException("RESEND payload must be 6 bytes, got " + p.length);
            ByteBuffer b = wrap(p);
            return new ResendRequest(u16(b), u16(b), u16(b));
        }
    }

    /** ACK: the command with sequence number {@code seq} and type {@code type} is accepted (or completed, for HOME). */
    public record Ack(int seq, int type) {
        public byte[] encode() {
            return ByteBuffer.allocate(3).putShort((short) seq).put((byte) type).array();
        }

        public static Ack decode(byte[] p) throws ProtocolException {
            if (p.length != 3) throw new ProtocolException("ACK payload must be 3 bytes, got " + p.length);
            ByteBuffer b = wrap(p);
            return new Ack(u16(b), b.get() & 0xFF);
        }
    }

    /** NAK: the command {@code seq} is refused with {@code code}. */
    public record Nak(int seq, int type, ErrorCode code) {
        public byte[] encode() {
            return ByteBuffer.allocate(4).putShort((short) seq).put((byte) type).put((byte) code.code()).array();
        }

        public static Nak decode(byte[] p) throws ProtocolException {
            if (p.length != 4) throw new ProtocolException("NAK payload must be 4 bytes, got " + p.length);
            ByteBuffer b = wrap(p);
            return new Nak(u16(b), b.get() & 0xFF, ErrorCode.of(b.get()));
        }
    }

    /** PROGRESS: phase 1 = homing, 2 = scanning; {@code done} of {@code total}. */
    public record Progress(int phase, int done, int total) {
        public static final int HOMING = 1, SCANNING = 2;

        public byte[] encode() {
            return ByteBuffer.allocate(5).put((byte) phase).putShort((short) done).putShort((short) total).array();
        }

        public static Progress decode(byte[] p) throws ProtocolException {
            if (p.length != 5) throw new ProtocolException("PROGRESS payload must be 5 bytes, got " + p.length);
            ByteBuffer b = wrap(p);
            return new Progress(b.get() & 0xFF, u16(b), u16(b));
        }
    }

    /**
     * RANGE_PROFILE: one column of radii. Payload: step (2), rows (2), validity mask (⌈rows/8⌉ bytes,
     * bit r%8 of byte r/8 set = row r valid, LSB first), radii (rows × 2, unit 0.01 mm; 0 where invalid).
     */
    public record RangeProfile(int step, int rows, boolean[] valid, int[] radiusCounts) {
        public byte[] encode() {
            int maskLen = (rows + 7) / 8;
            ByteBuffer b = ByteBuffer.allocate(4 + maskLen + 2 * rows).putShort((short) step).putShort((short) rows);
            byte[] mask = new byte[maskLen];
            for (int r = 0; r < rows; r++) if (valid[r]) mask[r >> 3] |= (byte) (1 << (r & 7));
            b.put(mask);
            for (int r = 0; r < rows; r++) b.putShort((short) (valid[r] ? radiusCounts[r] : 0));
            return b.array();
        }

        public static RangeProfile decode(byte[] p) throws ProtocolException {
            if (p.length < 4) throw new ProtocolException("RANGE_PROFILE payload too short (" + p.length + " bytes)");
            ByteBuffer b = wrap(p);
            int step = u16(b), rows = u16(b);
            int maskLen = (rows + 7) / 8;
            if (p.length != 4 + maskLen + 2 * rows) {
                throw new ProtocolException("RANGE_PROFILE for " + rows + " rows must be " + (4 + maskLen + 2 * rows)
                        + " bytes, got " + p.length);
            }
            byte[] mask = new byte[maskLen];
            b.get(mask);
            boolean[] valid = new boolean[rows];
            int[] radii = new int[rows];
            for (int r = 0; r < rows; r++) {
                valid[r] = (mask[r >> 3] & (1 << (r & 7))) != 0;
                radii[r] = u16(b);
            }
            return new RangeProfile(step, rows, valid, radii);
        }

        /** Radius of row r in mm (NaN where invalid). */
        public double radiusMm(int r) {
            return valid[r] ? radiusCounts[r] * RADIUS_UNIT_MM : Double.NaN;
        }
    }

    /** TEXTURE_STRIP: one column of colours. Payload: step (2), rows (2), rows × (R, G, B). */
    public record TextureStrip(int step, int rows, int[] rgb) {
        public byte[] encode() {
            ByteBuffer b = ByteBuffer.allocate(4 + 3 * rows).putShort((short) step).putShort((short) rows);
            for (int r = 0; r < rows; r++) b.put((byte) (rgb[r] >> 16)).put((byte) (rgb[r] >> 8)).put((byte) rgb[r]);
            return b.array();
        }

        public static TextureStrip decode(byte[] p) throws ProtocolException {
            if (p.length < 4) throw new ProtocolException("TEXTURE_STRIP payload too short (" + p.length + " bytes)");
            ByteBuffer b = wrap(p);
            int step = u16(b), rows = u16(b);
            if (p.length != 4 + 3 * rows) throw new ProtocolException("TEXTURE_STRIP for " + rows + " rows must be " + (4 + 3 * rows)
                    + " bytes, got " + p.length);
            int[] rgb = new int[rows];
            for (int r = 0; r < rows; r++) rgb[r] = ((b.get() & 0xFF) << 16) | ((b.get() & 0xFF) << 8) | (b.get() & 0xFF);
            return new TextureStrip(step, rows, rgb);
        }
    }

    /** SCAN_DONE: the arm finished its turn; {@code sent} step columns were sent (of {@code steps}). */
    public record ScanDone(int steps, int sent) {
        public byte[] encode() {
            return ByteBuffer.allocate(4).putShort((short) steps).putShort((short) sent).array();
        }

        public static ScanDone decode(byte[] p) throws ProtocolException {
            if (p.length != 4) throw new ProtocolException("SCAN_DONE payload must be 4 bytes, got " + p.length);
            ByteBuffer b = wrap(p);
            return new ScanDone(u16(b), u16(b));
        }
    }

    /** ERROR: the scanner gave up; code and a text for the operator. */
    public record ErrorReport(ErrorCode code, String text) {
        public byte[] encode() {
            byte[] t = text.getBytes(StandardCharsets.UTF_8);
            ByteBuffer b = ByteBuffer.allocate(2 + Math.min(255, t.length)).put((byte) code.code());
            putString(b, t);
            return b.array();
        }

        public static ErrorReport decode(byte[] p) throws ProtocolException {
            ByteBuffer b = wrap(p);
            try {
                return new ErrorReport(ErrorCode.of(b.get()), getString(b));
            } catch (BufferUnderflowException e) {
                throw new ProtocolException("ERROR payload too short (" + p.length + " bytes)");
            }
        }
    }

    private static ByteBuffer wrap(byte[] p) {
        return ByteBuffer.wrap(p);
    }

    private static int u16(ByteBuffer b) {
        return b.getShort() & 0xFFFF;
    }

    private static void putString(ByteBuffer b, byte[] s) {
        int n = Math.min(255, s.length);
        b.put((byte) n).put(s, 0, n);
    }

    private static String getString(ByteBuffer b) {
        int n = b.get() & 0xFF;
        byte[] s = new byte[n];
        b.get(s);
        return new String(s, StandardCharsets.UTF_8);
    }

    private static void end(ByteBuffer b, String what) throws ProtocolException {
        if (b.hasRemaining()) throw new ProtocolException(what + " payload has " + b.remaining() + " extra byte(s)");
    }
}
