package org.facefit.mesh.io;

import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.Reader;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;

/**
 * A byte stream of UTF-16 text re-encoded as UTF-8, so that the byte-level OBJ/MTL lexer reads
 * UTF-16 files written by some Windows tools. Decodes chunk by chunk (never the whole file); a high
 * surrogate at the end of a chunk waits for its partner.
 */
final class Utf16ToUtf8 extends InputStream {
    private final Reader reader;
    private final char[] chars = new char[8192];
    private int carried; // 1 when chars[0] holds a high surrogate carried from the last chunk
    private byte[] bytes = new byte[0];
    private int pos;
    private boolean eof;

    Utf16ToUtf8(InputStream in, Charset utf16) {
        this.reader = new InputStreamReader(in, utf16);
    }

    private boolean refill() throws IOException {
        while (pos >= bytes.length) {
            if (eof) return false;
            int n = reader.read(chars, carried, chars.length - carried);
            if (n < 0) {
                eof = true;
                bytes = carried > 0 ? new String(chars, 0, carried).getBytes(StandardCharsets.UTF_8) : new byte[0];
                carried = 0;
            } else {
                int end = carried + n;
                int keep = Character.isHighSurrogate(chars[end - 1]) ? 1 : 0;
                bytes = new String(chars, 0, end - keep).getBytes(StandardCharsets.UTF_8);
                if (keep == 1) chars[0] = chars[end - 1];
                carried = keep;
            }
            pos = 0;
        }
        return true;
    }

    @Override
    public int read() throws IOException {
        return refill() ? bytes[pos++] & 0xFF : -1;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        if (len == 0) return 0;
        if (!refill()) return -1;
        int k = Math.min(len, bytes.length - pos);
        System.arraycopy(bytes, pos, b, off, k);
        pos += k;
        return k;
    }

    @Override
    public void close() throws IOException {
        reader.close();
    }
}
