package org.facefit.cli;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Iterator;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import java.util.zip.DeflaterOutputStream;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.stream.MemoryCacheImageOutputStream;

/**
 * Hostile files, generated into a test's temporary folder (never committed): damaged and oversized
 * images, meshes with absurd numbers, projects with degenerate points. Each maker returns the path.
 */
final class HostileCorpus {
    private final Path dir;

    HostileCorpus(Path dir) {
        this.dir = dir;
    }

    Path text(String name, String content) throws IOException {
        return Files.writeString(dir.resolve(name), content, StandardCharsets.UTF_8);
    }

    Path bytes(String name, byte[] content) throws IOException {
        return Files.write(dir.resolve(name), content);
    }

    /** A named pipe (FIFO): opening it for reading blocks until a writer comes. */
    Path fifo(String name) throws IOException, InterruptedException {
        Path p = dir.resolve(name);
        Process pr = new ProcessBuilder("mkfifo", p.toString()).inheritIO().start();
        if (pr.waitFor() != 0) throw new IOException("mkfifo failed");
        return p;
    }

    // ---- PNG ----

    static byte[] chunk(String type, byte[] data, Integer forcedCrc) {
        ByteBuffer b = ByteBuffer.allocate(12 + data.length);
        b.putInt(data.length).put(type.getBytes(StandardCharsets.ISO_8859_1)).put(data);
        CRC32 crc = new CRC32();
        crc.update(type.getBytes(StandardCharsets.ISO_8859_1));
        crc.update(data);
        b.putInt(forcedCrc != null ? forcedCrc : (int) crc.getValue());
        return b.array();
    }

    static byte[] ihdr(int w, int h) {
        return ByteBuffer.allocate(13).putInt(w).putInt(h).put((byte) 8).put((byte) 2).put((byte) 0).put((byte) 0).put((byte) 0).array();
    }

    /** Deflated RGB rows (filter 0) of a w × h grey image, streamed so a huge one costs no memory. */
    static byte[] idat(int w, int h) throws IOException {
        ByteArrayOutputStream bo = new ByteArrayOutputStream();
        try (OutputStream z = new DeflaterOutputStream(bo, new Deflater(9))) {
            byte[] row = new byte[1 + 3 * w];
            Arrays.fill(row, 1, row.length, (byte) 0x80);
            for (int y = 0; y < h; y++) z.write(row);
        }
        return bo.toByteArray();
    }

    static byte[] png(byte[]... chunks) {
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        o.writeBytes(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'});
        for (byte[] c : chunks) o.writeBytes(c);
        return o.toByteArray();
    }

    Path png(String name, int w, int h) throws IOException {
        return bytes(name, png(chunk("IHDR", ihdr(w, h), null), chunk("IDAT", idat(w, h), null), chunk("IEND", new byte[0], null)));
    }

    Path pngBadIhdrCrc() throws IOException {
        return bytes("bad-ihdr-crc.png", png(chunk("IHDR", ihdr(8, 8), 0), chunk("IDAT", idat(8, 8), null), chunk("IEND", new byte[0], null)));
    }

    Path pngBadIdatCrc() throws IOException {
        return bytes("bad-idat-crc.png", png(chunk("IHDR", ihdr(8, 8), null), chunk("IDAT", idat(8, 8), 1), chunk("IEND", new byte[0], null)));
    }

    Path pngUnknownCritical() throws IOException {
        return bytes("critical.png", png(chunk("IHDR", ihdr(8, 8), null), chunk("ZZZZ", new byte[] {1, 2}, null),
                chunk("IDAT", idat(8, 8), null), chunk("IEND", new byte[0], null)));
    }

    Path pngTruncated() throws IOException {
        byte[] whole = png(chunk("IHDR", ihdr(64, 64), null), chunk("IDAT", idat(64, 64), null), chunk("IEND", new byte[0], null));
        return bytes("truncated.png", Arrays.copyOf(whole, whole.length - 20));
    }

    /**
     * A small file declaring w × h (a decompression bomb when large), with valid chunks and CRCs; its
     * IDAT holds the first {@link #BOMB_ROWS} rows only, since the decoder must refuse it from the
     * header before it reads any (deflating all 20000 rows costs a test half a minute).
     */
    Path pngBomb(String name, int w, int h) throws IOException {
        return bytes(name, png(chunk("IHDR", ihdr(w, h), null), chunk("IDAT", idat(w, Math.min(h, BOMB_ROWS)), null),
                chunk("IEND", new byte[0], null)));
    }

    static final int BOMB_ROWS = 64;

    // ---- JPEG, BMP ----

    static BufferedImage noise(int w, int h) {
        BufferedImage b = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        java.util.Random r = new java.util.Random(w * 7919L + h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) b.setRGB(x, y, (x * 3 & 0xFF) << 16 | (y * 5 & 0xFF) << 8 | r.nextInt(256));
        return b;
    }

    static byte[] jpeg(BufferedImage b, boolean progressive) throws IOException {
        Iterator<ImageWriter> it = ImageIO.getImageWritersByFormatName("jpeg");
        ImageWriter w = it.next();
        ByteArrayOutputStream bo = new ByteArrayOutputStream();
        try (MemoryCacheImageOutputStream out = new MemoryCacheImageOutputStream(bo)) {
            w.setOutput(out);
            ImageWriteParam p = w.getDefaultWriteParam();
            if (progressive) p.setProgressiveMode(ImageWriteParam.MODE_DEFAULT);
            w.write(null, new IIOImage(b, null, null), p);
        } finally {
            w.dispose();
        }
        return bo.toByteArray();
    }

    Path jpegCut(String name, boolean progressive, double keep) throws IOException {
        byte[] all = jpeg(noise(320, 240), progressive);
        return bytes(name, Arrays.copyOf(all, (int) (all.length * keep)));
    }

    Path bmpTruncated() throws IOException {
        ByteArrayOutputStream bo = new ByteArrayOutputStream();
        ImageIO.write(noise(64, 64), "bmp", bo);
        byte[] all = bo.toByteArray();
        return bytes("truncated.bmp", Arrays.copyOf(all, all.length / 3));
    }

    // ---- meshes ----

    static final String TETRA = "v 1 1 1\nv -1 -1 1\nv -1 1 -1\nv 1 -1 -1\nf 1 2 4\nf 1 4 3\nf 1 3 2\nf 2 3 4\n";

    Path tetraWithVertex(String name, String vertex) throws IOException {
        return text(name, TETRA.replaceFirst("v 1 1 1", "v " + vertex));
    }
}
