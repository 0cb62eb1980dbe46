package org.facefit.scanner;

/**
 * Text that came from a scanner, made safe to print: control characters (ESC sequences that move
 * the cursor or recolour the terminal, CR and LF that forge a second line, NUL, DEL, C1 controls)
 * are shown escaped ({@code \e}, {@code \r}, {@code \n}, {@code \xNN}), so a message stays the one
 * line FaceFit printed, whatever the scanner sent.
 */
public final class ScannerText {
    /** The longest scanner text shown; the rest is cut with a note of its length. */
    static final int MAX_CHARS = 200;

    private ScannerText() {
    }

    public static String sanitize(String s) {
        if (s == null) return "";
        StringBuilder b = new StringBuilder(Math.min(s.length(), MAX_CHARS) + 16);
        int n = Math.min(s.length(), MAX_CHARS);
        for (int i = 0; i < n; i++) {
            char c = s.charAt(i);
            switch (c) {
                case '\n' -> b.append("\\n");
                case '\r' -> b.append("\\r");
                case '\t' -> b.append("\\t");
                case 0x1B -> b.append("\\e");
                case '\\' -> b.append("\\\\");
                default -> {
                    if (Character.isISOControl(c) || c == '\u2028' || c == '\u2029' || Character.getType(c) == Character.FORMAT) {
                        b.append(String.format("\\x%02X", (int) c & 0xFFFF));
                    } else {
                        b.append(c);
                    }
                }
            }
        }
        if (s.length() > n) b.append("… (").append(s.length()).append(" characters)");
        return b.toString();
    }
}
