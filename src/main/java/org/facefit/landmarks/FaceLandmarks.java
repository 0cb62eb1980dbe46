package org.facefit.landmarks;

/**
 * The 478 landmarks of one face in photo pixels (x right, y down, origin at the top-left corner):
 * MediaPipe FaceMesh's 468 mesh points followed by the two irises (468–472 around the eye of corners
 * 33/133, the image's left eye of a frontal photo; 473–477 around 362/263), centre first.
 *
 * @param xyz       x, y, z of each point interleaved; z is relative depth in the same pixel scale
 *                  (smaller = nearer the camera)
 * @param presence  the landmark model's face-presence probability
 * @param detection the detection the crop came from
 */
public record FaceLandmarks(double[] xyz, double presence, Detection detection) {
    public static final int MESH_POINTS = 468, POINTS = 478;

    public FaceLandmarks {
        xyz = xyz.clone();
        if (xyz.length != 3 * POINTS) throw new IllegalArgumentException(xyz.length / 3 + " landmarks");
    }

    @Override
    public double[] xyz() { return xyz.clone(); }

    public double x(int i) { return xyz[3 * i]; }
    public double y(int i) { return xyz[3 * i + 1]; }
    public double z(int i) { return xyz[3 * i + 2]; }

    /** Distance in pixels between the eye corners 33 and 263 (the outer corners): the face's scale. */
    public double outerEyeDistance() { return Math.hypot(x(263) - x(33), y(263) - y(33)); }
}
