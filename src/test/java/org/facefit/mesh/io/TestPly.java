package org.facefit.mesh.io;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;

/**
 * A deliberately independent, minimal binary PLY writer for tests (not {@link PlyWriter}): a triangle
 * mesh with chosen property types and byte order, so the reader is checked against files written by
 * other code than its own writer.
 */
final class TestPly {
    private TestPly() {
    }

    /** Value types as in the PLY header. */
    static int size(String type) {
        return switch (type) {
            case "char", "uchar", "int8", "uint8" -> 1;
            case "short", "ushort", "int16", "uint16" -> 2;
            case "int", "uint", "float", "int32", "uint32", "float32" -> 4;
            case "double", "float64" -> 8;
            default -> throw new IllegalArgumentException(type);
        };
    }

    static void put(ByteBuffer b, String type, double v) {
        switch (type) {
            case "char", "uchar", "int8", "uint8" -> b.put((byte) (long) v);
            case "short", "ushort", "int16", "uint16" -> b.putShort((short) (long) v);
            case "int", "uint", "int32", "uint32" -> b.putInt((int) (long) v);
            case "float", "float32" -> b.putFloat((float) v);
            default -> b.putDouble(v);
        }
    }

    /** The header text of {@link #binary}. */
    static String header(boolean littleEndian, int v, int f, String posType, String countType, String indexType) {
        return "ply\nformat " + (littleEndian ? "binary_little_endian" : "binary_big_endian") + " 1.0\n"
                + "comment test file\n"
                + "element vertex " + v + "\nproperty " + posType + " x\nproperty " + posType + " y\nproperty " + posType + " z\n"
                + "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                + "element face " + f + "\nproperty list " + countType + " " + indexType + " vertex_indices\n"
                + "property list uchar short skipme\n"
                + "end_header\n";
    }

    /**
     * A binary PLY of the given triangles; every vertex gets colour (v mod 256, 0, 255) and every face
     * an extra list {@code skipme} of (t mod 3) shorts, which the reader must skip.
     */
    static byte[] binary(boolean littleEndian, double[] pos, int[] tri, String posType, String countType, String indexType) {
        int v = pos.length / 3, f = tri.length / 3;
        byte[] h = header(littleEndian, v, f, posType, countType, indexType).getBytes(StandardCharsets.US_ASCII);
        int size = h.length + v * (3 * size(posType) + 3) + f * (size(countType) + 3 * size(indexType) + 1) + 2 * 3 * f;
        ByteBuffer b = ByteBuffer.allocate(size).order(littleEndian ? ByteOrder.LITTLE_ENDIAN : ByteOrder.BIG_ENDIAN);
        b.put(h);
        for (int i = 0; i < v; i++) {
            for (int k = 0; k < 3; k++) put(b, posType, pos[3 * i + k]);
            b.put((byte) i).put((byte) 0).put((byte) 255);
        }
        for (int t = 0; t < f; t++) {
            put(b, countType, 3);
            for (int k = 0; k < 3; k++) put(b, indexType, tri[3 * t + k]);
            b.put((byte) (t % 3));
            for (int k = 0; k < t % 3; k++) b.putShort((short) k);
        }
        byte[] out = new byte[b.position()];
        b.flip();
        b.get(out);
        return out;
    }
}
