package org.facefit.mesh.io;

import java.nio.charset.StandardCharsets;

/**
 * Number parsing straight from bytes, without a String per token. Decimal numbers with at most 15
 * significant digits and a decimal exponent within ±22 are computed exactly (one correctly rounded
 * multiplication or division of two exactly representable doubles, Clinger's fast path); anything
 * else, after the syntax has been checked here, falls back to {@link Double#parseDouble}.
 */
final class AsciiNumbers {
    private static final double[] POW10 = new double[23];
    static {
        POW10[0] = 1;
        for (int i = 1; i < POW10.length; i++) POW10[i] = POW10[i - 1] * 10;
    }

    /** The result of {@link #parseDouble} for text that is not a decimal number. */
    static final double SYNTAX_ERROR = Double.NaN;
    /** Value returned by {@link #parseLong} for text that is not an integer. */
    static final long NOT_AN_INTEGER = Long.MIN_VALUE;

    private AsciiNumbers() {
    }

    /**
     * Parses a decimal number ({@code [+-]digits[.digits][(e|E)[+-]digits]}, digits on at least one side
     * of the point) from {@code b[start, end)}; returns {@link #SYNTAX_ERROR} (NaN) for anything else,
     * including the words nan and inf. Overflow gives an infinity.
     */
    static double parseDouble(byte[] b, int start, int end) {
        int i = start;
        boolean neg = false;
        if (i < end && (b[i] == '-' || b[i] == '+')) {
            neg = b[i] == '-';
            i++;
        }
        long mant = 0;
        int sig = 0;     // significant digits taken into mant
        int exp10 = 0;   // decimal exponent adjustment
        int digits = 0;
        boolean exact = true;
        while (i < end && b[i] >= '0' && b[i] <= '9') {
            int d = b[i] - '0';
            if (sig < 18) {
                if (mant != 0 || d != 0) {
                    mant = mant * 10 + d;
                    sig++;
                }
            } else {
                exp10++;
                if (d != 0) exact = false;
            }
            digits++;
            i++;
        }
        if (i < end && b[i] == '.') {
            i++;
            while (i < end && b[i] >= '0' && b[i] <= '9') {
                int d = b[i] - '0';
                if (sig < 18) {
                    if (mant != 0 || d != 0) {
                        mant = mant * 10 + d;
                        sig++;
                    }
                    exp10--;
                } else if (d != 0) {
                    exact = false;
                }
                digits++;
                i++;
            }
        }
        if (digits == 0) return SYNTAX_ERROR;
        if (i < end && (b[i] == 'e' || b[i] == 'E')) {
            i++;
            boolean eneg = false;
            if (i < end && (b[i] == '-' || b[i] == '+')) {
                eneg = b[i] == '-';
                i++;
            }
            int e = 0, ed = 0;
            while (i < end && b[i] >= '0' && b[i] <= '9') {
                if (e < 100000) e = e * 10 + (b[i] - '0');
                ed++;
                i++;
            }
            if (ed == 0) return SYNTAX_ERROR;
            exp10 += eneg ? -e : e;
        }
        if (i != end) return SYNTAX_ERROR;
        if (mant == 0) return neg ? -0.0 : 0.0;
        if (exact && sig <= 15 && exp10 >= -22 && exp10 <= 22) {
            double v = mant;
            v = exp10 >= 0 ? v * POW10[exp10] : v / POW10[-exp10];
            return neg ? -v : v;
        }
        return Double.parseDouble(new String(b, start, end - start, StandardCharsets.ISO_8859_1));
    }

    /** True if the token looks like a spelled-out non-finite value (nan, inf, infinity, with a sign). */
    static boolean isNonFiniteWord(byte[] b, int start, int end) {
        int i = start;
        if (i < end && (b[i] == '-' || b[i] == '+')) i++;
        if (i >= end) return false;
        int c = b[i] | 0x20;
        return c == 'n' || c == 'i';
    }

    /** Parses {@code [+-]digits}; saturates at ±2^62 so huge values stay out of range but not wrong-signed. */
    static long parseLong(byte[] b, int start, int end) {
        int i = start;
        boolean neg = false;
        if (i < end && (b[i] == '-' || b[i] == '+')) {
            neg = b[i] == '-';
            i++;
        }
        if (i >= end) return NOT_AN_INTEGER;
        long v = 0;
        for (; i < end; i++) {
            int d = b[i] - '0';
            if (d < 0 || d > 9) return NOT_AN_INTEGER;
            v = v <= (1L << 62) / 10 ? Math.min(1L << 62, v * 10 + d) : 1L << 62;
        }
        return neg ? -v : v;
    }

    /** The token as text for messages, cut to 40 characters, control bytes shown as '?'. */
    static String show(byte[] b, int start, int end) {
        int n = Math.min(end - start, 40);
        String s = new String(b, start, n, StandardCharsets.UTF_8);
        StringBuilder sb = new StringBuilder(s.length());
        for (int k = 0; k < s.length(); k++) {
            char c = s.charAt(k);
            sb.append(Character.isISOControl(c) || c == '\uFFFD' ? '?' : c);
        }
        if (end - start > n) sb.append('…');
        return sb.toString();
    }
}
