package org.facefit.facespace;

import org.facefit.files.InputFiles;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.EnumMap;
import org.facefit.files.AtomicFiles;

/**
 * The face-space file: a versioned binary, little-endian, read in one pass.
 * <pre>
 * bytes 0–7   magic "FFSPACE" then 0
 * int32       format version ({@value #VERSION})
 * int32       vertex count of the reference topology
 * float64     keep fraction
 * int32       number of spaces (the global one first, then one per region)
 * per space:  int32 name length, UTF-8 name ("GLOBAL" or a FaceRegion name),
 *             int32 vertex count m, int32 mode count k, int32 sample count, float64 total variance,
 *             int32[m] vertices, float64[3m] mean, float64[k] variances, float64[k·3m] modes (row by row)
 * </pre>
 */
public final class FaceSpaceIO {
    static final byte[] MAGIC = {'F', 'F', 'S', 'P', 'A', 'C', 'E', 0};
    public static final int VERSION = 1;
    static final String GLOBAL = "GLOBAL";

    private FaceSpaceIO() {
    }

    /** Writes atomically (a temporary file renamed into place). */
    public static void write(FaceSpace space, Path file) throws IOException {
        AtomicFiles.write(file, encode(space), true);
    }

    /** The file's bytes. */
    public static byte[] encode(FaceSpace space) {
        long size = 8 + 4 + 4 + 8 + 4 + size(GLOBAL, space.global());
        for (FaceRegion r : FaceRegion.values()) size += size(r.name(), space.region(r));
        if (size > Integer.MAX_VALUE - 16) throw new IllegalArgumentException("face space too large for one file: " + size + " bytes");
        ByteBuffer b = ByteBuffer.allocate((int) size).order(ByteOrder.LITTLE_ENDIAN);
        b.put(MAGIC).putInt(VERSION).putInt(space.vertexCount()).putDouble(space.keepFraction()).putInt(1 + FaceRegion.values().length);
        put(b, GLOBAL, space.global());
        for (FaceRegion r : FaceRegion.values()) put(b, r.name(), space.region(r));
        return b.array();
    }

    private static long size(String name, PcaSpace s) {
        long m = s.vertexCount(), k = s.modeCount();
        return 4 + name.getBytes(StandardCharsets.UTF_8).length + 4 * 3 + 8 + 4 * m + 8 * (3 * m + k + 3 * m * k);
    }

    private static void put(ByteBuffer b, String name, PcaSpace s) {
        byte[] n = name.getBytes(StandardCharsets.UTF_8);
        int m = s.vertexCount(), k = s.modeCount(), d = 3 * m;
        b.putInt(n.length).put(n).putInt(m).putInt(k).putInt(s.sampleCount()).putDouble(s.totalVariance());
        for (int v : s.vertices()) b.putInt(v);
        for (int j = 0; j < d; j++) b.putDouble(s.mean(j));
        for (int i = 0; i < k; i++) b.putDouble(s.variance(i));
        for (int i = 0; i < k; i++) for (int j = 0; j < d; j++) b.putDouble(s.mode(i, j));
    }

    /** Reads a face-space file. */
    public static FaceSpace read(Path file) throws IOException {
        if (!Files.isRegularFile(file)) throw new IOException(file + ": no such file");
        return decode(ByteBuffer.wrap(InputFiles.readAllBytes(file)), file.toString());
    }

    /** Reads a face space from a stream (e.g. a bundled resource). */
    public static FaceSpace read(InputStream in, String name) throws IOException {
        return decode(ByteBuffer.wrap(in.readAllBytes()), name);
    }

    static FaceSpace decode(ByteBuffer b, String name) throws FaceSpaceFormatException {
        b.order(ByteOrder.LITTLE_ENDIAN);
        Cursor c = new Cursor(b, name);
        c.need(MAGIC.length, "the magic number");
        for (byte m : MAGIC) {
            if (b.get() != m) throw new FaceSpaceFormatException(name, 0, "not a FaceFit face-space file (bad magic number)");
        }
        int version = c.intAt("the format version");
        if (version != VERSION) throw c.fail(-4, "unsupported format version " + version + " (this FaceFit reads " + VERSION + ")");
        int nv = c.count("the vertex count", Integer.MAX_VALUE);
        double keep = c.doubleAt("the keep fraction");
        if (!(keep > 0 && keep <= 1)) throw c.fail(-8, "keep fraction " + keep + " is not in (0, 1]");
        int spaces = c.count("the number of spaces", 64);
        if (spaces != 1 + FaceRegion.values().length) throw c.fail(-4, spaces + " spaces, expected " + (1 + FaceRegion.values().length));
        PcaSpace global = null;
        EnumMap<FaceRegion, PcaSpace> regions = new EnumMap<>(FaceRegion.class);
        for (int i = 0; i < spaces; i++) {
            int start = b.position();
            int len = c.count("a space name's length", 64);
            c.need(len, "a space name");
            byte[] nb = new byte[len];
            b.get(nb);
            String space = new String(nb, StandardCharsets.UTF_8);
            PcaSpace s = space(c, nv, space);
            if (i == 0) {
                if (!space.equals(GLOBAL)) throw new FaceSpaceFormatException(name, start, "the first space is " + space + ", not GLOBAL");
                if (s.vertexCount() != nv) throw new FaceSpaceFormatException(name, start, "the global space covers "
                        + s.vertexCount() + " of " + nv + " vertices");
                global = s;
            } else {
                FaceRegion r;
                try {
                    r = FaceRegion.valueOf(space);
                } catch (IllegalArgumentException e) {
                    throw new FaceSpaceFormatException(name, start, "unknown region " + space);
                }
                if (regions.put(r, s) != null) throw new FaceSpaceFormatException(name, start, "region " + space + " appears twice");
            }
        }
        if (b.hasRemaining()) throw c.fail(0, b.remaining() + " bytes after the last space");
        return new FaceSpace(nv, keep, global, regions);
    }

    private static PcaSpace space(Cursor c, int nv, String space) throws FaceSpaceFormatException {
        ByteBuffer b = c.b;
        int m = c.count("the vertex count of " + space, nv);
        int k = c.count("the mode count of " + space, 3 * m + 1);
        int samples = c.count("the sample count of " + space, Integer.MAX_VALUE);
        double total = c.doubleAt("the total variance of " + space);
        int d = 3 * m;
        c.need(4L * m + 8L * (d + k + (long) k * d), "the arrays of " + space);
        int[] vertices = new int[m];
        for (int i = 0; i < m; i++) {
            vertices[i] = b.getInt();
            if (vertices[i] < 0 || vertices[i] >= nv) throw c.fail(-4, space + ": vertex " + vertices[i] + " is not in 0.." + (nv - 1));
        }
        double[] mean = new double[d];
        b.asDoubleBuffer().get(mean);
        b.position(b.position() + 8 * d);
        double[] var = new double[k];
        b.asDoubleBuffer().get(var);
        b.position(b.position() + 8 * k);
        double[][] modes = new double[k][d];
        for (int i = 0; i < k; i++) {
            b.asDoubleBuffer().get(modes[i]);
            b.position(b.position() + 8 * d);
        }
        for (double x : mean) if (!Double.isFinite(x)) throw c.fail(0, space + ": non-finite mean coordinate");
        return new PcaSpace(vertices, mean, modes, var, total, samples);
    }

    /** Bounds-checked reads that report the byte offset. */
    private static final class Cursor {
        final ByteBuffer b;
        final String name;

        Cursor(ByteBuffer b, String name) {
            this.b = b;
            this.name = name;
        }

        void need(long bytes, String what) throws FaceSpaceFormatException {
            if (b.remaining() < bytes) {
                throw new FaceSpaceFormatException(name, b.position(), "file ends while reading " + what + " (" + bytes
                        + " bytes needed, " + b.remaining() + " left)");
            }
        }

        int intAt(String what) throws FaceSpaceFormatException {
            need(4, what);
            return b.getInt();
        }

        double doubleAt(String what) throws FaceSpaceFormatException {
            need(8, what);
            return b.getDouble();
        }

        int count(String what, int max) throws FaceSpaceFormatException {
            int v = intAt(what);
            if (v < 0 || v > max) throw fail(-4, what + " is " + v + (v < 0 ? ", negative" : ", more than " + max));
            return v;
        }

        FaceSpaceFormatException fail(int back, String problem) {
            return new FaceSpaceFormatException(name, b.position() + back, problem);
        }
    }
}
