package org.facefit.texture;

import java.util.Arrays;
import org.facefit.mesh.Mesh;

/**
 * Per texture pixel covered by a rest-of-head triangle (pixel centres, {@link UvRaster}): the height y and the
 * forward normal component n<sub>z</sub> (+z toward a frontal camera) of the surface point it shows, interpolated
 * from the vertices at the pixel's barycentric coordinates. Where several triangles cover one pixel (the UV map of
 * the rest of the head overlaps itself at the neck) the most camera-facing one is kept: that is the surface a
 * frontal photo shows at that pixel.
 *
 * @param nz W·H forward normal component, NaN where no rest-of-head triangle covers the pixel
 * @param y  W·H height of the surface point (mesh units), meaningful where nz is not NaN
 */
record RestCoverage(float[] nz, float[] y) {
    /**
     * The coverage of the triangles not in {@code isFace}.
     *
     * @param uv      #V by 2 UVs (OBJ convention, v up)
     * @param normals #V by 3 vertex normals ({@link org.facefit.mesh.VertexNormals})
     */
    static RestCoverage of(Mesh mesh, double[] uv, boolean[] isFace, double[] normals, int w, int h) {
        int[] tris = mesh.triangles();
        double[] pos = mesh.positions();
        float[] bestNz = new float[w * h], bestY = new float[w * h];
        Arrays.fill(bestNz, Float.NaN);
        for (int t = 0; t < isFace.length; t++) {
            if (isFace[t]) continue;
            int a = tris[3 * t], b = tris[3 * t + 1], c = tris[3 * t + 2];
            UvRaster.triangle(uv, tris, t, w, h, (x, yy, b0, b1, b2) -> {
                int i = yy * w + x;
                double nz = b0 * normals[3 * a + 2] + b1 * normals[3 * b + 2] + b2 * normals[3 * c + 2];
                if (Float.isNaN(bestNz[i]) || nz > bestNz[i]) {
                    bestNz[i] = (float) nz;
                    bestY[i] = (float) (b0 * pos[3 * a + 1] + b1 * pos[3 * b + 1] + b2 * pos[3 * c + 1]);
                }
            });
        }
        return new RestCoverage(bestNz, bestY);
    }
}
