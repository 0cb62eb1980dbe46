package org.facefit.paint.job;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.InterleavedU8;
import java.util.Arrays;
import org.facefit.craft.FaceDistance;
import org.facefit.image.TriangleRaster;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.VertexNormals;

/**
 * The target side of the analogy: B is the face seen from the front (orthographic, +z towards the viewer), framed on
 * the reference face regions, drawn as Lambert shading under one light from the upper left (ambient
 * {@value #AMBIENT}) — a shading portrait standing in for the paper's structural rendering (§4). Keeps the depth of
 * every pixel so the texture bake knows which surface points the front view sees.
 */
final class FrontShading {
    /** Ambient share of the shading. */
    static final double AMBIENT = 0.15;
    /** Half the square's side over half the face regions' larger extent. */
    static final double FRAME = 1.1;
    private static final double[] LIGHT = unit(-0.35, 0.45, 1);

    final InterleavedU8 b;
    /** Per pixel the largest z seen (NaN where the head is not). */
    final float[] depth;
    /** Per pixel whether the surface seen there belongs to a face region (all three vertices of its triangle). */
    final boolean[] onFace;
    final int size;
    /** Portrait x = (X − x0) / scale, y = (y0 − Y) / scale. */
    final double x0, y0, scale;

    FrontShading(PaintFace face, int size) {
        this.size = size;
        Mesh m = face.mesh();
        double[] p = m.positions();
        int[] fv = FaceDistance.faceVertices(face.reference());
        double minX = Double.MAX_VALUE, minY = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        for (int v : fv) {
            minX = Math.min(minX, p[3 * v]);
            maxX = Math.max(maxX, p[3 * v]);
            minY = Math.min(minY, p[3 * v + 1]);
            maxY = Math.max(maxY, p[3 * v + 1]);
        }
        double half = FRAME * 0.5 * Math.max(maxX - minX, maxY - minY);
        x0 = 0.5 * (minX + maxX) - half;
        y0 = 0.5 * (minY + maxY) + half;
        scale = 2 * half / size;
        double[] n = VertexNormals.compute(m);
        depth = new float[size * size];
        Arrays.fill(depth, Float.NaN);
        onFace = new boolean[size * size];
        boolean[] inFace = new boolean[m.vertexCount()];
        for (int v : fv) inFace[v] = true;
        GrayF32 shade = new GrayF32(size, size);
        int[] t = m.triangles();
        TriangleRaster raster = TriangleRaster.pixels(size, size, 1e-9);
        for (int k = 0; k < t.length / 3; k++) {
            int i = t[3 * k], j = t[3 * k + 1], l = t[3 * k + 2];
            boolean faceTriangle = inFace[i] && inFace[j] && inFace[l];
            raster.fill(x(p[3 * i]), y(p[3 * i + 1]), x(p[3 * j]), y(p[3 * j + 1]), x(p[3 * l]), y(p[3 * l + 1]),
                    (px, py, b0, b1, b2) -> {
                        float z = (float) (b0 * p[3 * i + 2] + b1 * p[3 * j + 2] + b2 * p[3 * l + 2]);
                        int q = py * size + px;
                        if (!Float.isNaN(depth[q]) && depth[q] >= z) return;
                        depth[q] = z;
                        onFace[q] = faceTriangle;
                        double nx = b0 * n[3 * i] + b1 * n[3 * j] + b2 * n[3 * l];
                        double ny = b0 * n[3 * i + 1] + b1 * n[3 * j + 1] + b2 * n[3 * l + 1];
                        double nz = b0 * n[3 * i + 2] + b1 * n[3 * j + 2] + b2 * n[3 * l + 2];
                        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
                        double d = len == 0 ? 0 : Math.max(0, (nx * LIGHT[0] + ny * LIGHT[1] + nz * LIGHT[2]) / len);
                        shade.data[q] = (float) (255 * (AMBIENT + (1 - AMBIENT) * d));
                    });
        }
        b = LuminancePortrait.grey(shade);
    }

    double x(double worldX) {
        return (worldX - x0) / scale;
    }

    double y(double worldY) {
        return (y0 - worldY) / scale;
    }

    /** Vertex {@code v} of the face in portrait pixels (x, y). */
    double[] point(Mesh m, int v) {
        return new double[] {x(m.x(v)), y(m.y(v))};
    }

    private static double[] unit(double x, double y, double z) {
        double l = Math.sqrt(x * x + y * y + z * z);
        return new double[] {x / l, y / l, z / l};
    }
}
