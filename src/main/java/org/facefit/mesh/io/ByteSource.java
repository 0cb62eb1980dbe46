package org.facefit.mesh.io;

import java.io.EOFException;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.ReadableByteChannel;

/**
 * A buffered reader of bytes and binary scalars from a channel that knows its byte offset, for
 * messages such as "byte 1234: …". Never holds more than its 64 KiB buffer.
 */
final class ByteSource {
    private final ReadableByteChannel ch;
    private final ByteBuffer buf = ByteBuffer.allocate(1 << 16);
    private long consumedBefore; // bytes consumed before the current buffer content
    private boolean eof;

    ByteSource(ReadableByteChannel ch) {
        this.ch = ch;
        buf.limit(0);
    }

    void order(ByteOrder o) {
        buf.order(o);
    }

    /** Offset of the next byte to be read. */
    long position() {
        return consumedBefore + buf.position();
    }

    /** Makes at least {@code n} (≤ 64 KiB) bytes available; false if the input ends first. */
    boolean ensure(int n) throws IOException {
        if (buf.remaining() >= n) return true;
        if (eof) return false;
        consumedBefore += buf.position();
        buf.compact();
        while (buf.position() < n) {
            int r = ch.read(buf);
            if (r < 0) {
                eof = true;
                break;
            }
        }
        buf.flip();
        return buf.remaining() >= n;
    }

    /** The next byte (0–255) or -1 at the end. */
    int read() throws IOException {
        if (!buf.hasRemaining() && !ensure(1)) return -1;
        return buf.get() & 0xFF;
    }

    /** The next byte without consuming it, or -1. */
    int peek() throws IOException {
        if (!buf.hasRemaining() && !ensure(1)) return -1;
        return buf.get(buf.position()) & 0xFF;
    }

    private void need(int n) throws IOException {
        if (!ensure(n)) throw new EOFException();
    }

    byte getByte() throws IOException { need(1); return buf.get(); }
    short getShort() throws IOException { need(2); return buf.getShort(); }
    int getInt() throws IOException { need(4); return buf.getInt(); }
    float getFloat() throws IOException { need(4); return buf.getFloat(); }
    double getDouble() throws IOException { need(8); return buf.getDouble(); }

    /** Skips {@code n} bytes; false if the input ends first. */
    boolean skip(long n) throws IOException {
        while (n > 0) {
            if (!buf.hasRemaining() && !ensure(1)) return false;
            int k = (int) Math.min(n, buf.remaining());
            buf.position(buf.position() + k);
            n -= k;
        }
        return true;
    }
}
