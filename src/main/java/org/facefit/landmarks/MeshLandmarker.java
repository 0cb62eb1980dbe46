package org.facefit.landmarks;

import boofcv.struct.image.InterleavedU8;

/**
 * The 468-point face mesh and the two irises of one detected face. The crop is MediaPipe's: the
 * detection box's centre, rotated so that the eye keypoints lie on a horizontal line, its longer
 * side enlarged by {@link #FACE_SCALE}; each eye crop is centred between its corners, rotated along
 * them and {@link #EYE_SCALE} times their distance wide, the second eye mirrored (the iris model
 * sees one kind of eye).
 */
final class MeshLandmarker {
    static final double FACE_SCALE = 1.5;
    static final double EYE_SCALE = 2.3;
    /** Eye corners (first, second) whose crops give the irises 468–472 and 473–477. */
    private static final int[][] EYES = {{33, 133}, {362, 263}};

    private final FaceModels models;

    MeshLandmarker(FaceModels models) {
        this.models = models;
    }

    /** The crop window of a detection. */
    static CropWindow window(Detection d) {
        double angle = -Math.atan2(-(d.ky(1) - d.ky(0)), d.kx(1) - d.kx(0));
        return new CropWindow(d.centreX(), d.centreY(), Math.max(d.width(), d.height()) * FACE_SCALE, angle);
    }

    /**
     * MediaPipe's tracking crop from landmarks: the centre of their axis-aligned bounding box, the
     * rotation of the outer eye corners 33 → 263, the box's longer side enlarged by {@link #FACE_SCALE}.
     */
    static CropWindow window(FaceLandmarks lm) {
        double x0 = Double.POSITIVE_INFINITY, y0 = x0, x1 = Double.NEGATIVE_INFINITY, y1 = x1;
        for (int i = 0; i < FaceLandmarks.MESH_POINTS; i++) {
            x0 = Math.min(x0, lm.x(i));
            x1 = Math.max(x1, lm.x(i));
            y0 = Math.min(y0, lm.y(i));
            y1 = Math.max(y1, lm.y(i));
        }
        double angle = Math.atan2(lm.y(263) - lm.y(33), lm.x(263) - lm.x(33));
        return new CropWindow((x0 + x1) / 2, (y0 + y1) / 2, Math.max(x1 - x0, y1 - y0) * FACE_SCALE, angle);
    }

    /** Landmarks of the face in the detection; {@code irises} false leaves points 468–477 at the eye centres. */
    FaceLandmarks landmarks(InterleavedU8 photo, Detection d, boolean irises) {
        return landmarks(photo, d, window(d), irises);
    }

    /** Landmarks again, in the crop that the first landmarks give (less dependent on the detector's box). */
    FaceLandmarks refine(InterleavedU8 photo, FaceLandmarks first) {
        return landmarks(photo, first.detection(), window(first), true);
    }

    private FaceLandmarks landmarks(InterleavedU8 photo, Detection d, CropWindow w, boolean withIrises) {
        int n = FaceModels.MESH_SIZE;
        float[][] out = models.runMesh(w.tensor(photo, n, 0f, 1f, false, false));
        double[] xyz = new double[3 * FaceLandmarks.POINTS];
        for (int i = 0; i < FaceLandmarks.MESH_POINTS; i++) {
            double u = out[0][3 * i] / n, v = out[0][3 * i + 1] / n;
            xyz[3 * i] = w.photoX(u, v);
            xyz[3 * i + 1] = w.photoY(u, v);
            xyz[3 * i + 2] = out[0][3 * i + 2] / n * w.size();
        }
        for (int e = 0; e < EYES.length; e++) {
            if (!withIrises) {
                eyeCentres(xyz, EYES[e][0], EYES[e][1], FaceLandmarks.MESH_POINTS + 5 * e);
                continue;
            }
            irises(photo, xyz, EYES[e][0], EYES[e][1], e == 1, FaceLandmarks.MESH_POINTS + 5 * e);
        }
        double presence = 1 / (1 + Math.exp(-out[1][0]));
        return new FaceLandmarks(xyz, presence, d);
    }

    private static void eyeCentres(double[] xyz, int a, int b, int first) {
        for (int k = 0; k < 5; k++) for (int c = 0; c < 3; c++) xyz[3 * (first + k) + c] = (xyz[3 * a + c] + xyz[3 * b + c]) / 2;
    }

    private void irises(InterleavedU8 photo, double[] xyz, int a, int b, boolean mirror, int first) {
        double ax = xyz[3 * a], ay = xyz[3 * a + 1], bx = xyz[3 * b], by = xyz[3 * b + 1];
        double dist = Math.hypot(bx - ax, by - ay);
        CropWindow w = new CropWindow((ax + bx) / 2, (ay + by) / 2, Math.max(dist, 1) * EYE_SCALE, Math.atan2(by - ay, bx - ax));
        int n = FaceModels.IRIS_SIZE;
        float[] iris = models.runIris(w.tensor(photo, n, 0f, 1f, false, mirror))[1];
        for (int k = 0; k < 5; k++) {
            double u = iris[3 * k] / n, v = iris[3 * k + 1] / n;
            if (mirror) u = 1 - u;
            int o = 3 * (first + k);
            xyz[o] = w.photoX(u, v);
            xyz[o + 1] = w.photoY(u, v);
            xyz[o + 2] = iris[3 * k + 2] / n * w.size();
        }
    }
}
