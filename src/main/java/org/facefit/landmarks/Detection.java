package org.facefit.landmarks;

/**
 * One face the detector found, in photo pixels (x right, y down, origin at the top-left corner).
 *
 * @param x0        left edge of the box
 * @param y0        top edge of the box
 * @param width     box width
 * @param height    box height
 * @param keypoints six keypoints x, y interleaved: the subject's right eye, left eye, nose tip,
 *                  mouth centre, right ear tragion, left ear tragion (the image's left eye first
 *                  for a frontal photo)
 * @param score     detector confidence in [0, 1]
 */
public record Detection(double x0, double y0, double width, double height, double[] keypoints, double score) {
    public Detection {
        keypoints = keypoints.clone();
        if (keypoints.length != 12) throw new IllegalArgumentException(keypoints.length + " keypoint values");
    }

    public double centreX() { return x0 + width / 2; }
    public double centreY() { return y0 + height / 2; }
    public double area() { return width * height; }

    /** Keypoint k's x. */
    public double kx(int k) { return keypoints[2 * k]; }
    /** Keypoint k's y. */
    public double ky(int k) { return keypoints[2 * k + 1]; }

    @Override
    public double[] keypoints() { return keypoints.clone(); }

    /** Intersection over union of the two boxes. */
    public double iou(Detection o) {
        double ix = Math.max(0, Math.min(x0 + width, o.x0 + o.width) - Math.max(x0, o.x0));
        double iy = Math.max(0, Math.min(y0 + height, o.y0 + o.height) - Math.max(y0, o.y0));
        double inter = ix * iy;
        double union = area() + o.area() - inter;
        return union > 0 ? inter / union : 0;
    }
}
