package org.facefit.mesh.io;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.facefit.files.AtomicFiles;
import org.facefit.mesh.Mesh;

/**
 * Writes binary STL atomically ({@link AtomicFiles}): an 80-byte header, the triangle count, and per
 * triangle its unit normal (from the corner positions, zero for a degenerate triangle) and three
 * corners as 32-bit floats. STL keeps positions only: texture coordinates, normals, groups and
 * materials are not written, and {@link StlReader} welds the corners back into shared vertices.
 */
public final class StlWriter {
    private StlWriter() {
    }

    public static void write(Mesh mesh, Path file) throws IOException {
        FiniteValues.require(mesh, file.toString());
        AtomicFiles.write(file, out -> write(mesh, out));
    }

    /** Writes binary STL to {@code out} (not closed). */
    public static void write(Mesh mesh, OutputStream out) throws IOException {
        OutputStream o = new BufferedOutputStream(out, 1 << 16);
        ByteBuffer b = ByteBuffer.allocate(1 << 15).order(ByteOrder.LITTLE_ENDIAN);
        byte[] header = new byte[StlReader.HEADER];
        byte[] text = "FaceFit binary STL".getBytes(StandardCharsets.US_ASCII);
        System.arraycopy(text, 0, header, 0, text.length);
        b.put(header).putInt(mesh.triangleCount());
        double[] p = mesh.positions();
        int[] t = mesh.triangles();
        for (int f = 0; f < mesh.triangleCount(); f++) {
            if (b.remaining() < StlReader.FACET_BYTES) {
                o.write(b.array(), 0, b.position());
                b.clear();
            }
            int i = 3 * t[3 * f], j = 3 * t[3 * f + 1], k = 3 * t[3 * f + 2];
            double ux = p[j] - p[i], uy = p[j + 1] - p[i + 1], uz = p[j + 2] - p[i + 2];
            double vx = p[k] - p[i], vy = p[k + 1] - p[i + 1], vz = p[k + 2] - p[i + 2];
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
            double s = len > 0 ? 1 / len : 0;
            b.putFloat((float) (nx * s)).putFloat((float) (ny * s)).putFloat((float) (nz * s));
            for (int c : new int[] {i, j, k}) b.putFloat((float) p[c]).putFloat((float) p[c + 1]).putFloat((float) p[c + 2]);
            b.putShort((short) 0);
        }
        o.write(b.array(), 0, b.position());
        o.flush();
    }
}
