package org.facefit.mesh.io;

import java.io.EOFException;
import java.io.IOException;
import org.facefit.mesh.io.PlyReader.Type;

/**
 * The scalars of a PLY body one by one, binary (the byte order set on the source) or ascii
 * (whitespace-separated tokens, their lines counted), and errors placed at the line or the byte.
 */
final class PlyValues {
    private final ByteSource in;
    private final String name;
    private final int format;
    private long line;

    // ascii token state
    private final byte[] tok = new byte[256];
    private int tokLen;
    private long tokLine;

    /**
     * @param format 0 ascii, 1 little endian, 2 big endian
     * @param line   the line the body starts on
     */
    PlyValues(ByteSource in, String name, int format, long line) {
        this.in = in;
        this.name = name;
        this.format = format;
        this.line = line;
        this.tokLine = line;
    }

    /** The line of the last ascii token read (of the body's start before any). */
    long tokenLine() {
        return tokLine;
    }

    /** An error in the data: at the line (ascii) or the byte (binary). */
    MeshFormatException dataError(long byteAt, String problem) {
        return format == 0 ? MeshFormatException.atLine(name, tokLine, problem) : MeshFormatException.atByte(name, byteAt, problem);
    }

    /** Reads one scalar of the given type (binary or ascii) as a double. */
    double value(Type t, String what) throws IOException {
        if (format == 0) return asciiValue(t, what);
        long at = in.position();
        try {
            return switch (t) {
                case INT8 -> in.getByte();
                case UINT8 -> in.getByte() & 0xFF;
                case INT16 -> in.getShort();
                case UINT16 -> in.getShort() & 0xFFFF;
                case INT32 -> in.getInt();
                case UINT32 -> in.getInt() & 0xFFFFFFFFL;
                case FLOAT32 -> in.getFloat();
                case FLOAT64 -> in.getDouble();
            };
        } catch (EOFException e) {
            throw dataError(at, "file ends while reading '" + what + "'");
        }
    }

    private double asciiValue(Type t, String what) throws IOException {
        if (!nextToken()) throw MeshFormatException.atLine(name, line, "file ends while reading '" + what + "'");
        double d = AsciiNumbers.parseDouble(tok, 0, tokLen);
        if (Double.isNaN(d)) {
            if (!t.integer && AsciiNumbers.isNonFiniteWord(tok, 0, tokLen)) {
                throw MeshFormatException.atLine(name, tokLine, "'" + what + "' is not a finite number: '" + AsciiNumbers.show(tok, 0, tokLen) + "'");
            }
            throw MeshFormatException.atLine(name, tokLine, "'" + what + "' is not a number: '" + AsciiNumbers.show(tok, 0, tokLen) + "'");
        }
        if (t.integer && d != Math.rint(d)) {
            throw MeshFormatException.atLine(name, tokLine, "'" + what + "' must be an integer, got '" + AsciiNumbers.show(tok, 0, tokLen) + "'");
        }
        return d;
    }

    /** Reads the next whitespace-separated ascii token; false at the end. */
    boolean nextToken() throws IOException {
        int c;
        while (true) {
            c = in.read();
            if (c < 0) return false;
            if (c == '\n') {
                line++;
            } else if (c == '\r') {
                if (in.peek() != '\n') line++;
            } else if (c != ' ' && c != '\t') {
                break;
            }
        }
        tokLine = line;
        tokLen = 0;
        while (true) {
            if (c < 0x20 || c >= 0x7F) {
                throw MeshFormatException.atLine(name, line, String.format("binary data (byte 0x%02X) in ascii data", c));
            }
            if (tokLen == tok.length) throw MeshFormatException.atLine(name, line, "value longer than " + tok.length + " characters");
            tok[tokLen++] = (byte) c;
            c = in.peek();
            if (c < 0 || c == ' ' || c == '\t' || c == '\n' || c == '\r') return true;
            in.read();
        }
    }
}
