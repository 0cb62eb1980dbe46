package org.facefit.paint;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.InterleavedU8;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.ReferenceModel;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.VertexNormals;

/**
 * The structural portrait of a face mesh in its texture layout (the analogy's B): Lambert shading
 * max(0, n · l) of the mesh's vertex normals under a light {@link #LIGHT} from the front and a little above, drawn
 * into texture space by the software {@link TextureLayout} raster (GL-free), blurred like the photo's shading
 * estimate, and over it the contour curves of the reference face ({@link ContourCurve}) but the face border (as
 * {@link PhotoPortrait}) at the layout's UVs of their vertices. Texels off the mesh take the mean shading.
 */
public final class TexturePortrait {
    /** The light direction (unit): +z out of the face, +y up. */
    static final double[] LIGHT = {0, 0.287, 0.958};
    /** Ambient share of the shading grey: grey = 255 (a + (1 − a) max(0, n · l)). */
    static final double AMBIENT = 0.2;
    /** A curve segment longer than this many eye distances crosses a UV seam and is not drawn. */
    static final double SEAM_JUMP = 0.35;

    private TexturePortrait() {
    }

    /**
     * @param layout      the face's texture layout
     * @param face        the face mesh (the reference topology; its positions give the shading)
     * @param ref         the reference face (its curves' vertex chains)
     * @param eyeDistance the outer-eye distance in texels
     */
    public static InterleavedU8 of(TextureLayout layout, Mesh face, ReferenceModel ref, double eyeDistance) {
        double[] n = VertexNormals.compute(face);
        int w = layout.width(), h = layout.height();
        float[] normal = new float[3 * w * h];
        layout.interpolate(n, 3, normal);
        boolean[] covered = layout.covered();
        GrayF32 shade = new GrayF32(w, h);
        double sum = 0;
        int count = 0;
        for (int i = 0; i < w * h; i++) {
            if (!covered[i]) continue;
            double nx = normal[3 * i], ny = normal[3 * i + 1], nz = normal[3 * i + 2];
            double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
            double dot = len > 0 ? (nx * LIGHT[0] + ny * LIGHT[1] + nz * LIGHT[2]) / len : 0;
            float g = (float) (255 * (AMBIENT + (1 - AMBIENT) * Math.max(0, dot)));
            shade.data[i] = g;
            sum += g;
            count++;
        }
        float mean = (float) (sum / Math.max(1, count));
        for (int i = 0; i < w * h; i++) if (!covered[i]) shade.data[i] = mean;
        PortraitCanvas c = new PortraitCanvas(shade, eyeDistance);
        double stroke = Math.max(1, PortraitCanvas.STROKE * eyeDistance);
        for (ContourCurve curve : ContourCurve.values()) {
            if (curve == ContourCurve.FACE_BORDER) continue;
            int[] chain = ref.curve(curve);
            double[] p = new double[2 * chain.length];
            for (int k = 0; k < chain.length; k++) {
                double[] t = layout.texel(chain[k]);
                p[2 * k] = t[0];
                p[2 * k + 1] = t[1];
            }
            c.stroke(p, curve.closed(), stroke, SEAM_JUMP * eyeDistance);
        }
        return c.image();
    }
}
