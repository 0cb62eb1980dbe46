package org.facefit.scanner;

/**
 * How to open a serial port: baud rate, data bits, parity, stop bits. The protocol's default is
 * 115200 8N1 (docs/scanner-protocol.md §1).
 */
public record SerialSettings(int baud, int dataBits, Parity parity, StopBits stopBits) {
    public enum Parity { NONE, ODD, EVEN, MARK, SPACE }

    public enum StopBits { ONE, ONE_POINT_FIVE, TWO }

    public static final SerialSettings DEFAULT = new SerialSettings(115200, 8, Parity.NONE, StopBits.ONE);

    public SerialSettings {
        if (baud <= 0) throw new IllegalArgumentException("baud rate must be positive, got " + baud);
        if (dataBits < 5 || dataBits > 8) throw new IllegalArgumentException("data bits must be 5..8, got " + dataBits);
    }

    public SerialSettings withBaud(int b) {
        return new SerialSettings(b, dataBits, parity, stopBits);
    }

    /** Parses "8N1", "7E2", "8O1.5" style framing. */
    public static SerialSettings parseFraming(int baud, String s) {
        if (s.length() < 3) throw new IllegalArgumentException("serial framing must look like 8N1, got '" + s + "'");
        int bits = s.charAt(0) - '0';
        Parity p = switch (Character.toUpperCase(s.charAt(1))) {
            case 'N' -> Parity.NONE;
            case 'O' -> Parity.ODD;
            case 'E' -> Parity.EVEN;
            case 'M' -> Parity.MARK;
            case 'S' -> Parity.SPACE;
            default -> throw new IllegalArgumentException("unknown parity '" + s.charAt(1) + "' in '" + s + "' (N, O, E, M, S)");
        };
        StopBits sb = switch (s.substring(2)) {
            case "1" -> StopBits.ONE;
            case "1.5" -> StopBits.ONE_POINT_FIVE;
            case "2" -> StopBits.TWO;
            default -> throw new IllegalArgumentException("stop bits must be 1, 1.5 or 2 in '" + s + "'");
        };
        return new SerialSettings(baud, bits, p, sb);
    }
}
