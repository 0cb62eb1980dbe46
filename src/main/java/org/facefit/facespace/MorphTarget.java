package org.facefit.facespace;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * A MakeHuman morph target restricted to the head: sparse per-vertex displacements (decimetres) in
 * head vertex ids. Read from MakeHuman's text format (one {@code hm08-index dx dy dz} line per moved
 * vertex, {@code #} comments) through a {@link HeadIndexMap}; lines for hm08 vertices outside the
 * head are dropped.
 */
public final class MorphTarget {
    private final String name;
    private final int[] vertices;
    private final double[] deltas;

    MorphTarget(String name, int[] vertices, double[] deltas) {
        if (deltas.length != 3 * vertices.length) throw new IllegalArgumentException("deltas must be 3 per vertex");
        this.name = name;
        this.vertices = vertices;
        this.deltas = deltas;
    }

    /**
     * Reads a target.
     *
     * @param in   the uncompressed text
     * @param name used in error messages (the file name)
     */
    public static MorphTarget read(InputStream in, String name, HeadIndexMap map) throws IOException {
        BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
        int[] vs = new int[256];
        double[] ds = new double[768];
        int n = 0, lineNo = 0;
        String line;
        while ((line = r.readLine()) != null) {
            lineNo++;
            line = line.trim();
            if (line.isEmpty() || line.startsWith("#")) continue;
            String[] p = fields(line);
            if (p == null) throw new IOException(name + ": line " + lineNo + ": expected 'index dx dy dz', got '" + line + "'");
            int head;
            double dx, dy, dz;
            try {
                head = map.headVertex(Integer.parseInt(p[0]));
                if (head < 0) continue;
                dx = Double.parseDouble(p[1]);
                dy = Double.parseDouble(p[2]);
                dz = Double.parseDouble(p[3]);
            } catch (NumberFormatException e) {
                throw new IOException(name + ": line " + lineNo + ": not a number in '" + line + "'");
            }
            if (!Double.isFinite(dx) || !Double.isFinite(dy) || !Double.isFinite(dz)) {
                throw new IOException(name + ": line " + lineNo + ": non-finite displacement");
            }
            if (head < 0) continue;
            if (n == vs.length) {
                vs = Arrays.copyOf(vs, 2 * n);
                ds = Arrays.copyOf(ds, 6 * n);
            }
            vs[n] = head;
            ds[3 * n] = dx;
            ds[3 * n + 1] = dy;
            ds[3 * n + 2] = dz;
            n++;
        }
        return new MorphTarget(name, Arrays.copyOf(vs, n), Arrays.copyOf(ds, 3 * n));
    }

    /** The four whitespace-separated fields of a trimmed line, or null when there are not four. */
    private static String[] fields(String line) {
        String[] out = new String[4];
        int n = 0, i = 0, len = line.length();
        while (i < len) {
            while (i < len && Character.isWhitespace(line.charAt(i))) i++;
            if (i == len) break;
            int start = i;
            while (i < len && !Character.isWhitespace(line.charAt(i))) i++;
            if (n == 4) return null;
            out[n++] = line.substring(start, i);
        }
        return n == 4 ? out : null;
    }

    public String name() { return name; }

    /** Number of head vertices the target moves. */
    public int size() { return vertices.length; }

    /** The moved head vertex of entry i. */
    public int vertex(int i) { return vertices[i]; }

    /** Adds weight × this target to flat #V by 3 positions. */
    public void addTo(double[] positions, double weight) {
        if (weight == 0) return;
        for (int i = 0; i < vertices.length; i++) {
            int v = 3 * vertices[i];
            positions[v] += weight * deltas[3 * i];
            positions[v + 1] += weight * deltas[3 * i + 1];
            positions[v + 2] += weight * deltas[3 * i + 2];
        }
    }

    /** The length of the displacement of entry i. */
    public double magnitude(int i) {
        return Math.sqrt(deltas[3 * i] * deltas[3 * i] + deltas[3 * i + 1] * deltas[3 * i + 1] + deltas[3 * i + 2] * deltas[3 * i + 2]);
    }
}
