package org.facefit.image.io;

import java.io.EOFException;
import java.io.IOException;
import java.util.Set;
import java.util.zip.CRC32;
import javax.imageio.stream.ImageInputStream;

/**
 * Checks a PNG file's chunk structure before it is decoded (PNG specification, ISO/IEC 15948, §5):
 * every chunk's CRC, no unknown critical chunk (a chunk whose type begins with an upper-case letter
 * and that this decoder does not know), one IHDR first, at least one IDAT, an IEND at the end. The
 * image decoder skips CRCs and unknown chunks, which would show a damaged file as if it were whole.
 *
 * <p>Streams through the file with a small buffer: no chunk is held in memory. The IHDR's size is
 * checked against the limits ({@link ImageFiles#checkSize}) as soon as it is read.
 */
final class PngChunks {
    static final byte[] SIGNATURE = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    private static final Set<String> CRITICAL = Set.of("IHDR", "PLTE", "IDAT", "IEND");
    /** The largest chunk length the specification allows (2^31 − 1). */
    private static final long MAX_LENGTH = 0x7FFFFFFFL;

    private PngChunks() {
    }

    /** Whether the stream starts with the PNG signature; the position is left where it was. */
    static boolean isPng(ImageInputStream in) throws IOException {
        in.mark();
        try {
            byte[] b = new byte[SIGNATURE.length];
            int n = 0;
            while (n < b.length) {
                int r = in.read(b, n, b.length - n);
                if (r < 0) return false;
                n += r;
            }
            return java.util.Arrays.equals(b, SIGNATURE);
        } finally {
            in.reset();
        }
    }

    /**
     * Walks the chunks from the stream's position (the signature) to IEND; the position is restored.
     *
     * @throws ImageFormatException naming the chunk, its byte offset and the damage
     */
    static void check(ImageInputStream in, String name) throws IOException {
        in.mark();
        try {
            in.skipBytes(SIGNATURE.length);
            byte[] buf = new byte[1 << 16];
            CRC32 crc = new CRC32();
            boolean first = true, idat = false;
            while (true) {
                long at = in.getStreamPosition();
                long length = readUInt(in, name, at, "chunk length");
                byte[] type = new byte[4];
                readFully(in, type, 4, name, at, "chunk type");
                String t = new String(type, java.nio.charset.StandardCharsets.ISO_8859_1);
                if (!t.chars().allMatch(c -> (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'))) {
                    throw new ImageFormatException(name, -1, at(at) + "PNG chunk type is not four letters (damaged file)");
                }
                if (length > MAX_LENGTH) throw new ImageFormatException(name, -1, at(at) + "PNG chunk " + t + " declares " + length + " bytes (damaged file)");
                if (first && !t.equals("IHDR")) throw new ImageFormatException(name, -1, at(at) + "PNG does not start with an IHDR chunk (found " + t + ")");
                first = false;
                if (Character.isUpperCase(t.charAt(0)) && !CRITICAL.contains(t)) {
                    throw new ImageFormatException(name, -1, at(at) + "PNG has an unknown critical chunk " + t + "; it cannot be decoded faithfully");
                }
                crc.reset();
                crc.update(type);
                for (long left = length; left > 0; ) {
                    int n = (int) Math.min(left, buf.length);
                    readFully(in, buf, n, name, at, "data of chunk " + t);
                    crc.update(buf, 0, n);
                    left -= n;
                }
                long stored = readUInt(in, name, at, "CRC of chunk " + t);
                if (stored != crc.getValue()) {
                    throw new ImageFormatException(name, -1, at(at) + "PNG chunk " + t + " is damaged (CRC " + hex(stored) + ", computed " + hex(crc.getValue()) + ")");
                }
                if (t.equals("IHDR") && length >= 8) ImageFiles.checkSize(name, "PNG", ihdrInt(buf, 0), ihdrInt(buf, 4));
                if (t.equals("IDAT")) idat = true;
                if (t.equals("IEND")) {
                    if (!idat) throw new ImageFormatException(name, -1, at(at) + "PNG has no image data (no IDAT chunk)");
                    return;
                }
            }
        } finally {
            in.reset();
        }
    }

    private static String at(long offset) {
        return "byte " + offset + ": ";
    }

    private static String hex(long v) {
        return String.format("%08x", v);
    }

    private static int ihdrInt(byte[] b, int at) {
        return (b[at] & 0xFF) << 24 | (b[at + 1] & 0xFF) << 16 | (b[at + 2] & 0xFF) << 8 | (b[at + 3] & 0xFF);
    }

    private static long readUInt(ImageInputStream in, String name, long at, String what) throws IOException {
        byte[] b = new byte[4];
        readFully(in, b, 4, name, at, what);
        return ((b[0] & 0xFFL) << 24) | ((b[1] & 0xFFL) << 16) | ((b[2] & 0xFFL) << 8) | (b[3] & 0xFFL);
    }

    private static void readFully(ImageInputStream in, byte[] b, int n, String name, long at, String what) throws IOException {
        int got = 0;
        try {
            while (got < n) {
                int r = in.read(b, got, n - got);
                if (r < 0) throw new EOFException();
                got += r;
            }
        } catch (EOFException e) {
            throw new ImageFormatException(name, -1, at(at) + "truncated PNG: the file ends in the " + what + " (no IEND chunk)");
        }
    }
}
