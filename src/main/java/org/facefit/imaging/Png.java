package org.facefit.imaging;

import org.facefit.files.AtomicFiles;

import java.io.BufferedInputStream;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.CRC32;
import java.util.zip.DataFormatException;
import java.util.zip.Deflater;
import java.util.zip.Inflater;

/**
 * A pure-Java PNG codec (ISO/IEC 15948), free of AWT so the core can read and write textures.
 *
 * <p>Encoder: 8-bit RGB (opaque images) or RGBA, one adaptive filter per row (the PNG
 * specification's "minimum sum of absolute differences" heuristic), zlib via {@link Deflater}.
 * <p>Decoder: colour types gray, gray+alpha, RGB, RGBA and palette; bit depths 1/2/4/8/16 as the
 * specification allows (16-bit samples are reduced to their high byte); all five filter types;
 * {@code tRNS} transparency. Adam7-interlaced files are rejected with a clear message. Every error
 * names the file and the byte offset of the offending chunk.
 */
public final class Png {
    private static final byte[] SIGNATURE = {(byte) 137, 80, 78, 71, 13, 10, 26, 10};
    /** Largest accepted image, in pixels (1 GiB of ARGB). Guards against absurd headers. */
    public static final long MAX_PIXELS = 1L << 28;
    private static final int IDAT_CHUNK = 1 << 16;

    private Png() {
    }

    // ------------------------------------------------------------------ encoding

    /** Writes {@code image} to {@code file} atomically (temp file in the same folder, then rename). */
    public static void write(RgbImage image, Path file) throws IOException {
        AtomicFiles.write(file, out -> write(image, out));
    }

    /** The PNG encoding of {@code image}. */
    public static byte[] encode(RgbImage image) {
        ByteArrayOutputStream bos = new ByteArrayOutputStream();
        try {
            write(image, bos);
        } catch (IOException e) {
            throw new IllegalStateException(e); // a ByteArrayOutputStream does not fail
        }
        return bos.toByteArray();
    }

    /** Writes the PNG encoding of {@code image} to {@code out} (not closed). */
    public static void write(RgbImage image, OutputStream out) throws IOException {
        int w = image.width(), h = image.height();
        boolean alpha = !image.isOpaque();
        int bpp = alpha ? 4 : 3;
        out.write(SIGNATURE);
        byte[] ihdr = new byte[13];
        putInt(ihdr, 0, w);
        putInt(ihdr, 4, h);
        ihdr[8] = 8;
        ihdr[9] = (byte) (alpha ? 6 : 2);
        writeChunk(out, "IHDR", ihdr, 13);

        int rowBytes = w * bpp;
        byte[] prev = new byte[rowBytes], cur = new byte[rowBytes];
        byte[][] candidates = new byte[5][rowBytes + 1];
        Deflater deflater = new Deflater(6);
        byte[] zbuf = new byte[IDAT_CHUNK];
        int zlen = 0;
        int[] px = image.argb();
        try {
            for (int y = 0; y < h; y++) {
                for (int x = 0, o = 0; x < w; x++) {
                    int p = px[y * w + x];
                    cur[o++] = (byte) (p >>> 16);
                    cur[o++] = (byte) (p >>> 8);
                    cur[o++] = (byte) p;
                    if (alpha) cur[o++] = (byte) (p >>> 24);
                }
                byte[] best = chooseFilter(cur, prev, bpp, candidates);
                deflater.setInput(best, 0, rowBytes + 1);
                while (!deflater.needsInput()) {
                    zlen += deflater.deflate(zbuf, zlen, zbuf.length - zlen);
                    if (zlen == zbuf.length) {
                        writeChunk(out, "IDAT", zbuf, zlen);
                        zlen = 0;
                    }
                }
                byte[] t = prev;
                prev = cur;
                cur = t;
            }
            deflater.finish();
            while (!deflater.finished()) {
                zlen += deflater.deflate(zbuf, zlen, zbuf.length - zlen);
                if (zlen == zbuf.length) {
                    writeChunk(out, "IDAT", zbuf, zlen);
                    zlen = 0;
                }
            }
            if (zlen > 0) writeChunk(out, "IDAT", zbuf, zlen);
        } finally {
            deflater.end();
        }
        writeChunk(out, "IEND", new byte[0], 0);
        out.flush();
    }

    /** Filters the row with all five filters and keeps the one with the least sum of |signed byte|. */
    private static byte[] chooseFilter(byte[] cur, byte[] prev, int bpp, byte[][] cand) {
        int n = cur.length;
        long bestSum = Long.MAX_VALUE;
        byte[] best = null;
        for (int f = 0; f < 5; f++) {
            byte[] out = cand[f];
            out[0] = (byte) f;
            long sum = 0;
            for (int i = 0; i < n; i++) {
                int a = i >= bpp ? cur[i - bpp] & 0xFF : 0;
                int b = prev[i] & 0xFF;
                int c = i >= bpp ? prev[i - bpp] & 0xFF : 0;
                int x = cur[i] & 0xFF;
                int pred = switch (f) {
                    case 0 -> 0;
                    case 1 -> a;
                    case 2 -> b;
                    case 3 -> (a + b) >>> 1;
                    default -> paeth(a, b, c);
                };
                byte v = (byte) (x - pred);
                out[i + 1] = v;
                sum += Math.abs(v);
            }
            if (sum < bestSum) {
                bestSum = sum;
                best = out;
            }
        }
        return best;
    }

    private static int paeth(int a, int b, int c) {
        int p = a + b - c;
        int pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        if (pa <= pb && pa <= pc) return a;
        return pb <= pc ? b : c;
    }

    private static void writeChunk(OutputStream out, String type, byte[] data, int len) throws IOException {
        byte[] head = new byte[8];
        putInt(head, 0, len);
        byte[] t = type.getBytes(StandardCharsets.US_ASCII);
        System.arraycopy(t, 0, head, 4, 4);
        out.write(head);
        out.write(data, 0, len);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(data, 0, len);
        byte[] c = new byte[4];
        putInt(c, 0, (int) crc.getValue());
        out.write(c);
    }

    private static void putInt(byte[] a, int o, int v) {
        a[o] = (byte) (v >>> 24);
        a[o + 1] = (byte) (v >>> 16);
        a[o + 2] = (byte) (v >>> 8);
        a[o + 3] = (byte) v;
    }

    // ------------------------------------------------------------------ decoding

    /** Reads a PNG file. */
    public static RgbImage read(Path file) throws IOException {
        try (InputStream in = new BufferedInputStream(Files.newInputStream(file))) {
            return read(in, file.toString());
        }
    }

    /** Decodes PNG bytes; {@code name} is used in error messages. */
    public static RgbImage decode(byte[] png, String name) throws IOException {
        return read(new ByteArrayInputStream(png), name);
    }

    /** Decodes a PNG stream (not closed); {@code name} is used in error messages. */
    public static RgbImage read(InputStream in, String name) throws IOException {
        return new Decoder(in, name).decode();
    }

    /** One decoding run: reads chunks with a running byte offset for error messages. */
    private static final class Decoder {
        private final InputStream in;
        private final String name;
        private long offset;
        private int width, height, bitDepth, colorType;
        private byte[] palette;      // RGB triples
        private byte[] paletteAlpha; // tRNS for palette images
        private int[] transparentKey; // tRNS for gray/RGB images (samples at file bit depth)
        private final ByteArrayOutputStream idat = new ByteArrayOutputStream();
        private long idatOffset = -1;

        Decoder(InputStream in, String name) {
            this.in = in;
            this.name = name;
        }

        private ImageFormatException error(long at, String problem) {
            return new ImageFormatException(name, at, problem);
        }

        private byte[] readFully(int n, String what) throws IOException {
            // readNBytes(int) grows its buffer as data arrives, so a corrupt length cannot make us
            // allocate gigabytes up front
            byte[] b = in.readNBytes(n);
            int got = b.length;
            if (got < n) throw error(offset + got, "file ends inside " + what);
            offset += n;
            return b;
        }

        private static int getInt(byte[] a, int o) {
            return ((a[o] & 0xFF) << 24) | ((a[o + 1] & 0xFF) << 16) | ((a[o + 2] & 0xFF) << 8) | (a[o + 3] & 0xFF);
        }

        RgbImage decode() throws IOException {
            byte[] sig = readFully(8, "the PNG signature");
            for (int i = 0; i < 8; i++) {
                if (sig[i] != SIGNATURE[i]) throw error(i, "not a PNG file (bad signature)");
            }
            boolean seenHeader = false, seenEnd = false, idatDone = false;
            while (!seenEnd) {
                long chunkStart = offset;
                byte[] head;
                try {
                    head = readFully(8, "a chunk header");
                } catch (ImageFormatException e) {
                    throw error(chunkStart, "file ends before the IEND chunk");
                }
                long len = getInt(head, 0) & 0xFFFFFFFFL;
                String type = new String(head, 4, 4, StandardCharsets.ISO_8859_1);
                for (int i = 4; i < 8; i++) {
                    int c = head[i] & 0xFF;
                    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'))) {
                        throw error(chunkStart + 4, "invalid chunk type bytes (corrupt file)");
                    }
                }
                if (len > Integer.MAX_VALUE - 16) throw error(chunkStart, "chunk " + type + " claims " + len + " bytes");
                if (!seenHeader && !type.equals("IHDR")) throw error(chunkStart, "first chunk is " + type + ", expected IHDR");
                byte[] data = readFully((int) len, "chunk " + type);
                byte[] crcBytes = readFully(4, "the CRC of chunk " + type);
                CRC32 crc = new CRC32();
                crc.update(head, 4, 4);
                crc.update(data);
                if ((int) crc.getValue() != getInt(crcBytes, 0)) {
                    throw error(chunkStart, "CRC mismatch in chunk " + type + " (corrupt file)");
                }
                switch (type) {
                    case "IHDR" -> {
                        if (seenHeader) throw error(chunkStart, "second IHDR chunk");
                        header(data, chunkStart);
                        seenHeader = true;
                    }
                    case "PLTE" -> {
                        if (len % 3 != 0 || len == 0 || len > 768) throw error(chunkStart, "PLTE chunk of " + len + " bytes");
                        palette = data;
                    }
                    case "tRNS" -> transparency(data, chunkStart);
                    case "IDAT" -> {
                        if (idatDone) throw error(chunkStart, "IDAT chunks are not consecutive");
                        if (idatOffset < 0) idatOffset = chunkStart;
                        idat.write(data);
                    }
                    case "IEND" -> seenEnd = true;
                    default -> {
                        if (Character.isUpperCase(type.charAt(0))) {
                            throw error(chunkStart, "unknown critical chunk " + type);
                        }
                    }
                }
                if (!type.equals("IDAT") && idatOffset >= 0) idatDone = true;
            }
            if (idatOffset < 0) throw error(offset, "no IDAT (image data) chunk");
            if (colorType == 3 && palette == null) throw error(offset, "palette image without a PLTE chunk");
            return pixels();
        }

        private void header(byte[] d, long at) throws ImageFormatException {
            if (d.length != 13) throw error(at, "IHDR has " + d.length + " bytes, expected 13");
            width = getInt(d, 0);
            height = getInt(d, 4);
            bitDepth = d[8] & 0xFF;
            colorType = d[9] & 0xFF;
            if (width <= 0 || height <= 0) throw error(at + 8, "image size " + (width & 0xFFFFFFFFL) + "x" + (height & 0xFFFFFFFFL));
            if ((long) width * height > MAX_PIXELS) throw error(at + 8, "image of " + width + "x" + height + " pixels is too large");
            boolean ok = switch (colorType) {
                case 0 -> bitDepth == 1 || bitDepth == 2 || bitDepth == 4 || bitDepth == 8 || bitDepth == 16;
                case 3 -> bitDepth == 1 || bitDepth == 2 || bitDepth == 4 || bitDepth == 8;
                case 2, 4, 6 -> bitDepth == 8 || bitDepth == 16;
                default -> false;
            };
            if (!ok) throw error(at + 16, "unsupported colour type " + colorType + " with bit depth " + bitDepth);
            if (d[10] != 0) throw error(at + 18, "unknown compression method " + d[10]);
            if (d[11] != 0) throw error(at + 19, "unknown filter method " + d[11]);
            if (d[12] == 1) throw error(at + 20, "Adam7-interlaced PNGs are not supported; save the image without interlacing");
            if (d[12] != 0) throw error(at + 20, "unknown interlace method " + d[12]);
        }

        private void transparency(byte[] d, long at) throws ImageFormatException {
            switch (colorType) {
                case 3 -> paletteAlpha = d;
                case 0 -> {
                    if (d.length != 2) throw error(at, "tRNS for a gray image needs 2 bytes");
                    transparentKey = new int[] {((d[0] & 0xFF) << 8) | (d[1] & 0xFF)};
                }
                case 2 -> {
                    if (d.length != 6) throw error(at, "tRNS for an RGB image needs 6 bytes");
                    transparentKey = new int[] {((d[0] & 0xFF) << 8) | (d[1] & 0xFF),
                        ((d[2] & 0xFF) << 8) | (d[3] & 0xFF), ((d[4] & 0xFF) << 8) | (d[5] & 0xFF)};
                }
                default -> throw error(at, "tRNS chunk not allowed for colour type " + colorType);
            }
        }

        private RgbImage pixels() throws IOException {
            int channels = switch (colorType) {
                case 0, 3 -> 1;
                case 4 -> 2;
                case 2 -> 3;
                default -> 4;
            };
            int bitsPerPixel = channels * bitDepth;
            int bpp = Math.max(1, bitsPerPixel / 8);
            long rowBytesL = ((long) width * bitsPerPixel + 7) / 8;
            if (rowBytesL > Integer.MAX_VALUE - 1) throw error(16, "rows too wide");
            int rowBytes = (int) rowBytesL;
            // deflate cannot compress better than about 1032:1; a header promising far more pixels
            // than the data can hold is corrupt, and is rejected before allocating the image
            long raw = (rowBytesL + 1) * height;
            if (raw / 1032 > idat.size() + 1024) {
                throw error(idatOffset, "image data (" + idat.size() + " bytes) is far too short for " + width + "x" + height + " pixels");
            }
            byte[] prev = new byte[rowBytes], cur = new byte[rowBytes];
            byte[] filterByte = new byte[1];
            int[] out = new int[width * height];
            Inflater inf = new Inflater();
            inf.setInput(idat.toByteArray());
            try {
                for (int y = 0; y < height; y++) {
                    inflateFully(inf, filterByte, y);
                    inflateFully(inf, cur, y);
                    unfilter(filterByte[0] & 0xFF, cur, prev, bpp, y);
                    convertRow(cur, out, y * width);
                    byte[] t = prev;
                    prev = cur;
                    cur = t;
                }
            } finally {
                inf.end();
            }
            return new RgbImage(width, height, out);
        }

        private void inflateFully(Inflater inf, byte[] buf, int row) throws IOException {
            int got = 0;
            try {
                while (got < buf.length) {
                    int n = inf.inflate(buf, got, buf.length - got);
                    if (n == 0) {
                        if (inf.finished() || inf.needsInput()) {
                            throw error(idatOffset, "image data ends early, in row " + row + " of " + height);
                        }
                        if (inf.needsDictionary()) throw error(idatOffset, "compressed data needs a preset dictionary");
                    }
                    got += n;
                }
            } catch (DataFormatException e) {
                throw error(idatOffset, "corrupt compressed image data in row " + row + " (" + e.getMessage() + ")");
            }
        }

        private void unfilter(int type, byte[] cur, byte[] prev, int bpp, int row) throws ImageFormatException {
            int n = cur.length;
            switch (type) {
                case 0 -> { }
                case 1 -> { for (int i = bpp; i < n; i++) cur[i] += cur[i - bpp]; }
                case 2 -> { for (int i = 0; i < n; i++) cur[i] += prev[i]; }
                case 3 -> {
                    for (int i = 0; i < n; i++) {
                        int a = i >= bpp ? cur[i - bpp] & 0xFF : 0;
                        cur[i] += (byte) ((a + (prev[i] & 0xFF)) >>> 1);
                    }
                }
                case 4 -> {
                    for (int i = 0; i < n; i++) {
                        int a = i >= bpp ? cur[i - bpp] & 0xFF : 0;
                        int c = i >= bpp ? prev[i - bpp] & 0xFF : 0;
                        cur[i] += (byte) paeth(a, prev[i] & 0xFF, c);
                    }
                }
                default -> throw error(idatOffset, "unknown filter type " + type + " in row " + row);
            }
        }

        /** Sample {@code i} (0-based, in units of samples) of the row, at the file's bit depth. */
        private int sampleAt(byte[] row, int i) {
            return switch (bitDepth) {
                case 16 -> ((row[2 * i] & 0xFF) << 8) | (row[2 * i + 1] & 0xFF);
                case 8 -> row[i] & 0xFF;
                default -> {
                    int perByte = 8 / bitDepth;
                    int b = row[i / perByte] & 0xFF;
                    int shift = 8 - bitDepth * (i % perByte + 1);
                    yield (b >>> shift) & ((1 << bitDepth) - 1);
                }
            };
        }

        /** Scales a sample to 8 bits: the high byte of 16-bit samples, bit replication for 1/2/4. */
        private int to8(int s) {
            return switch (bitDepth) {
                case 16 -> s >>> 8;
                case 8 -> s;
                case 4 -> s * 17;
                case 2 -> s * 85;
                default -> s * 255;
            };
        }

        private void convertRow(byte[] row, int[] out, int base) throws ImageFormatException {
            for (int x = 0; x < width; x++) {
                int a = 255, r, g, b;
                switch (colorType) {
                    case 0 -> {
                        int s = sampleAt(row, x);
                        r = g = b = to8(s);
                        if (transparentKey != null && s == transparentKey[0]) a = 0;
                    }
                    case 3 -> {
                        int idx = sampleAt(row, x);
                        if (3 * idx + 2 >= palette.length) {
                            throw error(idatOffset, "palette index " + idx + " beyond the " + palette.length / 3 + " palette entries");
                        }
                        r = palette[3 * idx] & 0xFF;
                        g = palette[3 * idx + 1] & 0xFF;
                        b = palette[3 * idx + 2] & 0xFF;
                        if (paletteAlpha != null && idx < paletteAlpha.length) a = paletteAlpha[idx] & 0xFF;
                    }
                    case 4 -> {
                        r = g = b = to8(sampleAt(row, 2 * x));
                        a = to8(sampleAt(row, 2 * x + 1));
                    }
                    case 2 -> {
                        int sr = sampleAt(row, 3 * x), sg = sampleAt(row, 3 * x + 1), sb = sampleAt(row, 3 * x + 2);
                        r = to8(sr);
                        g = to8(sg);
                        b = to8(sb);
                        if (transparentKey != null && sr == transparentKey[0] && sg == transparentKey[1] && sb == transparentKey[2]) a = 0;
                    }
                    default -> {
                        r = to8(sampleAt(row, 4 * x));
                        g = to8(sampleAt(row, 4 * x + 1));
                        b = to8(sampleAt(row, 4 * x + 2));
                        a = to8(sampleAt(row, 4 * x + 3));
                    }
                }
                out[base + x] = (a << 24) | (r << 16) | (g << 8) | b;
            }
        }
    }
}
