package org.facefit.mesh.io;

import org.facefit.files.AtomicFiles;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import org.facefit.mesh.Mesh;

/**
 * Writes Stanford PLY, ascii or binary little endian, atomically ({@link AtomicFiles}).
 *
 * <p>Vertex element: {@code double x y z} (doubles, so a round trip is exact), then when present
 * {@code double nx ny nz}, {@code double s t} and {@code uchar red green blue}. Face element:
 * {@code list uchar int vertex_indices}. PLY stores attributes per vertex, while a {@link Mesh} stores
 * them per corner: texture coordinates that differ between the corners of one vertex (a UV seam) are
 * written as a per-face {@code list uchar double texcoord} (the convention of MeshLab) instead of per
 * vertex; normals that differ per corner are reduced to the normal of the vertex's first corner.
 * Colours are quantized to 8 bits.
 */
public final class PlyWriter {
    public enum Encoding { ASCII, BINARY_LITTLE_ENDIAN }

    private PlyWriter() {
    }

    public static void write(Mesh mesh, Path file, Encoding encoding) throws IOException {
        FiniteValues.require(mesh, file.toString());
        AtomicFiles.write(file, out -> write(mesh, out, encoding));
    }

    /** Per-vertex values of a per-corner attribute, or null if some vertex has two different values. */
    private static double[] perVertex(Mesh mesh, double[] values, int[] corners, int dim, boolean force) {
        int v = mesh.vertexCount();
        int[] tri = mesh.triangles();
        int[] first = new int[v];
        Arrays.fill(first, -1);
        double[] out = new double[dim * v];
        for (int k = 0; k < tri.length; k++) {
            int vi = tri[k], ci = corners[k];
            if (first[vi] < 0) {
                first[vi] = ci;
                System.arraycopy(values, dim * ci, out, dim * vi, dim);
            } else if (first[vi] != ci && !force) {
                for (int d = 0; d < dim; d++) if (values[dim * ci + d] != values[dim * first[vi] + d]) return null;
            }
        }
        return out;
    }

    public static void write(Mesh mesh, OutputStream out, Encoding encoding) throws IOException {
        int v = mesh.vertexCount(), f = mesh.triangleCount();
        double[] pos = mesh.positions();
        double[] nrm = mesh.hasNormals() ? perVertex(mesh, mesh.normals(), mesh.triangleNormals(), 3, true) : null;
        double[] uv = mesh.hasTexCoords() ? perVertex(mesh, mesh.texCoords(), mesh.triangleTexCoords(), 2, false) : null;
        boolean cornerUv = mesh.hasTexCoords() && uv == null;
        double[] col = mesh.vertexColors();
        StringBuilder h = new StringBuilder();
        h.append("ply\nformat ").append(encoding == Encoding.ASCII ? "ascii" : "binary_little_endian").append(" 1.0\n");
        h.append("comment written by FaceFit\n");
        h.append("element vertex ").append(v).append('\n');
        h.append("property double x\nproperty double y\nproperty double z\n");
        if (nrm != null) h.append("property double nx\nproperty double ny\nproperty double nz\n");
        if (uv != null) h.append("property double s\nproperty double t\n");
        if (col != null) h.append("property uchar red\nproperty uchar green\nproperty uchar blue\n");
        h.append("element face ").append(f).append('\n');
        h.append("property list uchar int vertex_indices\n");
        if (cornerUv) h.append("property list uchar double texcoord\n");
        h.append("end_header\n");
        out.write(h.toString().getBytes(StandardCharsets.US_ASCII));
        int[] tri = mesh.triangles(), tt = mesh.triangleTexCoords();
        double[] allUv = mesh.texCoords();
        if (encoding == Encoding.ASCII) {
            Writer w = new BufferedWriter(new OutputStreamWriter(out, StandardCharsets.US_ASCII), 1 << 16);
            StringBuilder sb = new StringBuilder(256);
            for (int i = 0; i < v; i++) {
                sb.setLength(0);
                sb.append(pos[3 * i]).append(' ').append(pos[3 * i + 1]).append(' ').append(pos[3 * i + 2]);
                if (nrm != null) sb.append(' ').append(nrm[3 * i]).append(' ').append(nrm[3 * i + 1]).append(' ').append(nrm[3 * i + 2]);
                if (uv != null) sb.append(' ').append(uv[2 * i]).append(' ').append(uv[2 * i + 1]);
                if (col != null) sb.append(' ').append(byteOf(col[3 * i])).append(' ').append(byteOf(col[3 * i + 1])).append(' ').append(byteOf(col[3 * i + 2]));
                w.append(sb).append('\n');
            }
            for (int t = 0; t < f; t++) {
                sb.setLength(0);
                sb.append("3 ").append(tri[3 * t]).append(' ').append(tri[3 * t + 1]).append(' ').append(tri[3 * t + 2]);
                if (cornerUv) {
                    sb.append(" 6");
                    for (int c = 0; c < 3; c++) sb.append(' ').append(allUv[2 * tt[3 * t + c]]).append(' ').append(allUv[2 * tt[3 * t + c] + 1]);
                }
                w.append(sb).append('\n');
            }
            w.flush();
        } else {
            ByteBuffer b = ByteBuffer.allocate(1 << 16).order(ByteOrder.LITTLE_ENDIAN);
            for (int i = 0; i < v; i++) {
                if (b.remaining() < 128) flush(b, out);
                b.putDouble(pos[3 * i]).putDouble(pos[3 * i + 1]).putDouble(pos[3 * i + 2]);
                if (nrm != null) b.putDouble(nrm[3 * i]).putDouble(nrm[3 * i + 1]).putDouble(nrm[3 * i + 2]);
                if (uv != null) b.putDouble(uv[2 * i]).putDouble(uv[2 * i + 1]);
                if (col != null) b.put((byte) byteOf(col[3 * i])).put((byte) byteOf(col[3 * i + 1])).put((byte) byteOf(col[3 * i + 2]));
            }
            for (int t = 0; t < f; t++) {
                if (b.remaining() < 128) flush(b, out);
                b.put((byte) 3).putInt(tri[3 * t]).putInt(tri[3 * t + 1]).putInt(tri[3 * t + 2]);
                if (cornerUv) {
                    b.put((byte) 6);
                    for (int c = 0; c < 3; c++) b.putDouble(allUv[2 * tt[3 * t + c]]).putDouble(allUv[2 * tt[3 * t + c] + 1]);
                }
            }
            flush(b, out);
        }
        out.flush();
    }

    private static int byteOf(double c) {
        return (int) Math.round(Math.max(0, Math.min(1, c)) * 255);
    }

    private static void flush(ByteBuffer b, OutputStream out) throws IOException {
        out.write(b.array(), 0, b.position());
        b.clear();
    }
}
