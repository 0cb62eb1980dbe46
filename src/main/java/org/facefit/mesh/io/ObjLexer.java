package org.facefit.mesh.io;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.SequenceInputStream;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * Cuts an OBJ/MTL byte stream into statements without making a String per line: each call of
 * {@link #next()} leaves one logical statement in {@link #buf}{@code [0, len)}, with comments removed,
 * CR / LF / CRLF line ends, a trailing backslash joining the next physical line, a UTF-8 byte
 * order mark skipped and UTF-16 text with a byte order mark decoded ({@link Utf16ToUtf8}), both
 * noted in {@link #encodingNote()}. Statements longer than {@link #MAX_STATEMENT} bytes and control bytes that
 * never occur in text are errors, so a binary file or a file without line ends fails fast instead of
 * filling the memory.
 */
final class ObjLexer {
    /** Longest accepted statement in bytes (after joining continuation lines). */
    static final int MAX_STATEMENT = 64 * 1024;

    private InputStream in;
    private String encodingNote;
    private final String name;
    private final byte[] io = new byte[1 << 16];
    private int ioPos, ioLen;
    private boolean eof;
    private long physicalLine = 1;

    /** The current statement's bytes, {@code [0, len)}. */
    byte[] buf = new byte[256];
    int len;
    /** 1-based line on which the current statement starts. */
    long line;
    /** A CR was the last line end: a directly following LF belongs to it. */
    private boolean skipLf;

    ObjLexer(InputStream in, String name) throws IOException {
        this.in = in;
        this.name = name;
        fill();
        if (ioLen >= 3 && (io[0] & 0xFF) == 0xEF && (io[1] & 0xFF) == 0xBB && (io[2] & 0xFF) == 0xBF) {
            ioPos = 3;
            encodingNote = "UTF-8 byte order mark skipped";
        } else if (ioLen >= 2 && ((io[0] & 0xFF) == 0xFF && (io[1] & 0xFF) == 0xFE || (io[0] & 0xFF) == 0xFE && (io[1] & 0xFF) == 0xFF)) {
            Charset cs = (io[0] & 0xFF) == 0xFF ? StandardCharsets.UTF_16LE : StandardCharsets.UTF_16BE;
            InputStream rest = new SequenceInputStream(new ByteArrayInputStream(io, 2, ioLen - 2), in);
            this.in = new Utf16ToUtf8(rest, cs);
            encodingNote = "UTF-16 text (" + cs.name() + " byte order mark) decoded; OBJ files are usually UTF-8";
            fill();
        }
    }

    /** What was noticed about the text encoding (a byte order mark, UTF-16), or null for plain UTF-8. */
    String encodingNote() {
        return encodingNote;
    }

    private void fill() throws IOException {
        ioPos = 0;
        ioLen = 0;
        while (ioLen == 0) {
            int n = in.read(io, 0, io.length);
            if (n < 0) {
                eof = true;
                return;
            }
            ioLen = n;
        }
    }

    /** Advances to the next non-blank statement; false at the end of the input. */
    boolean next() throws IOException {
        while (true) {
            len = 0;
            line = physicalLine;
            boolean comment = false, content = false, lineEnd = false;
            // scan the I/O buffer directly (this loop is the reader's hot path)
            while (!lineEnd) {
                if (ioPos >= ioLen) {
                    if (eof) break;
                    fill();
                    if (eof) break;
                }
                byte[] b = io;
                int p = ioPos, n = ioLen;
                while (p < n) {
                    int c = b[p++] & 0xFF;
                    if (skipLf) {
                        skipLf = false;
                        if (c == '\n') continue;
                    }
                    if (c > 0x20 && c != '#' && c != 0x7F) { // ordinary printable byte
                        if (comment) continue;
                        if (len == buf.length) grow();
                        buf[len++] = (byte) c;
                        content = true;
                        continue;
                    }
                    if (c == '\n' || c == '\r') {
                        physicalLine++;
                        if (c == '\r') skipLf = true;
                        if (!comment && len > 0 && buf[len - 1] == '\\') {
                            buf[len - 1] = ' '; // continuation: the statement goes on on the next line
                            continue;
                        }
                        lineEnd = true;
                        break;
                    }
                    if (comment) continue;
                    if (c == '#') {
                        comment = true;
                    } else if (c == ' ' || c == '\t' || c == 0x0B || c == 0x0C) {
                        if (len == buf.length) grow();
                        buf[len++] = (byte) c;
                    } else {
                        ioPos = p;
                        throw MeshFormatException.atLine(name, physicalLine,
                                String.format("binary data (byte 0x%02X) where text was expected; not a text file?", c));
                    }
                }
                ioPos = p;
            }
            if (content) return true;
            if (!lineEnd) return false; // end of input
        }
    }

    private void grow() throws MeshFormatException {
        if (len >= MAX_STATEMENT) {
            throw MeshFormatException.atLine(name, line,
                    "statement longer than " + MAX_STATEMENT + " bytes (binary data or missing line ends?)");
        }
        buf = Arrays.copyOf(buf, Math.min(MAX_STATEMENT, 2 * buf.length));
    }

    static boolean isSpace(byte b) {
        return b == ' ' || b == '\t' || b == 0x0B || b == 0x0C;
    }
}
