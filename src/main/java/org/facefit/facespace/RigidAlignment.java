package org.facefit.facespace;

import org.facefit.fit.ScaledRigid;
import org.facefit.fit.Umeyama;

/**
 * Removes a face's pose before PCA: the rotation and translation (no scale: size is shape) that best
 * map the face's given vertices onto the reference's, in the least-squares sense (Umeyama 1991; the
 * rotation of the similarity is the rotation of the rigid fit), applied to every vertex. MakeHuman's
 * macro targets move and tilt the head with the body; without this the first modes would be pose.
 */
public final class RigidAlignment {
    private RigidAlignment() {
    }

    /**
     * @param face      #V by 3 positions, aligned in place
     * @param reference #V by 3 reference positions
     * @param vertices  the vertices that define the fit (the face regions)
     */
    public static void alignInPlace(double[] face, double[] reference, int[] vertices) {
        int n = vertices.length;
        double[] src = new double[3 * n], dst = new double[3 * n];
        double[] ms = new double[3], md = new double[3];
        for (int i = 0; i < n; i++) {
            for (int a = 0; a < 3; a++) {
                src[3 * i + a] = face[3 * vertices[i] + a];
                dst[3 * i + a] = reference[3 * vertices[i] + a];
                ms[a] += src[3 * i + a] / n;
                md[a] += dst[3 * i + a] / n;
            }
        }
        ScaledRigid sim = Umeyama.estimate(src, dst);
        double[] r = sim.rotation();
        for (int v = 0; v < face.length / 3; v++) {
            double x = face[3 * v] - ms[0], y = face[3 * v + 1] - ms[1], z = face[3 * v + 2] - ms[2];
            face[3 * v] = r[0] * x + r[1] * y + r[2] * z + md[0];
            face[3 * v + 1] = r[3] * x + r[4] * y + r[5] * z + md[1];
            face[3 * v + 2] = r[6] * x + r[7] * y + r[8] * z + md[2];
        }
    }
}
