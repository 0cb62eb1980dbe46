package org.facefit.paint;

/**
 * A face's own frame in a photo, from its MediaPipe landmarks: the origin midway between the eye centres (the means
 * of each eye's lid points), u along the eye line towards the face's left eye, v along its normal towards the chin
 * (landmark 152), both in pixels. A tilted or mirrored photo has the same (u, v) for the same facial point.
 */
record FaceFrame(double ox, double oy, double ux, double uy, double vx, double vy, double eyeDistance,
                 double[] mid0, double[] mid1) {

    static FaceFrame of(double[] xy) {
        MediaPipeRegions mp = MediaPipeRegions.embedded();
        double[] r = centre(xy, mp.get("rightEyeUpper0"), mp.get("rightEyeLower0"));
        double[] l = centre(xy, mp.get("leftEyeUpper0"), mp.get("leftEyeLower0"));
        double d = Math.hypot(l[0] - r[0], l[1] - r[1]);
        if (!(d > 0)) throw new PaintInputException("the landmarks put both eyes at one point");
        double ux = (l[0] - r[0]) / d, uy = (l[1] - r[1]) / d;
        double ox = (l[0] + r[0]) / 2, oy = (l[1] + r[1]) / 2;
        double vx = -uy, vy = ux;
        if ((xy[2 * 152] - ox) * vx + (xy[2 * 152 + 1] - oy) * vy < 0) {
            vx = -vx;
            vy = -vy;
        }
        return new FaceFrame(ox, oy, ux, uy, vx, vy, d, new double[] {xy[2 * 168], xy[2 * 168 + 1]},
                new double[] {xy[2 * 152], xy[2 * 152 + 1]});
    }

    private static double[] centre(double[] xy, int[] a, int[] b) {
        double sx = 0, sy = 0;
        for (int i : a) {
            sx += xy[2 * i];
            sy += xy[2 * i + 1];
        }
        for (int i : b) {
            sx += xy[2 * i];
            sy += xy[2 * i + 1];
        }
        int n = a.length + b.length;
        return new double[] {sx / n, sy / n};
    }

    double u(double x, double y) { return (x - ox) * ux + (y - oy) * uy; }

    double v(double x, double y) { return (x - ox) * vx + (y - oy) * vy; }

    /** A point moved by du along u and dv along v. */
    double[] offset(double x, double y, double du, double dv) {
        return new double[] {x + du * ux + dv * vx, y + du * uy + dv * vy};
    }

    /** Whether the point lies on the face's left of the midline from landmark 168 to 152. */
    boolean leftOfMidline(double x, double y) {
        double v0 = v(mid0[0], mid0[1]), v1 = v(mid1[0], mid1[1]);
        double u0 = u(mid0[0], mid0[1]), u1 = u(mid1[0], mid1[1]);
        double t = (v(x, y) - v0) / Math.max(1e-9, v1 - v0);
        return u(x, y) > u0 + t * (u1 - u0);
    }
}
