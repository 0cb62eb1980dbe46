package org.facefit.fit;

/**
 * A rotation, a per-axis scale and a translation: {@code x' = R · diag(s) · x + t}. With equal scales
 * it is a similarity (Umeyama 1991); with unequal ones the scale acts along the source's own axes
 * (the head's width, height and depth), which is what "scaling the generic head to the scan" means
 * (FaceFit paper §3).
 *
 * @param rotation    3 × 3 row-major, orthonormal with determinant +1
 * @param scale       (sx, sy, sz)
 * @param translation (tx, ty, tz)
 */
public record ScaledRigid(double[] rotation, double[] scale, double[] translation) {
    public static final ScaledRigid IDENTITY = new ScaledRigid(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1},
            new double[] {1, 1, 1}, new double[3]);

    public ScaledRigid {
        if (rotation.length != 9 || scale.length != 3 || translation.length != 3) throw new IllegalArgumentException("shapes 9, 3, 3");
        rotation = rotation.clone();
        scale = scale.clone();
        translation = translation.clone();
    }

    public static ScaledRigid similarity(double[] rotation, double s, double[] translation) {
        return new ScaledRigid(rotation, new double[] {s, s, s}, translation);
    }

    /** True if the three scales are equal (a similarity). */
    public boolean isSimilarity() {
        return scale[0] == scale[1] && scale[1] == scale[2];
    }

    /** The geometric mean of the scales. */
    public double meanScale() {
        return Math.cbrt(scale[0] * scale[1] * scale[2]);
    }

    /** Maps point {@code in[i..i+2]} to {@code out[o..o+2]} (in and out may be the same array and offset). */
    public void apply(double[] in, int i, double[] out, int o) {
        double x = scale[0] * in[i], y = scale[1] * in[i + 1], z = scale[2] * in[i + 2];
        double[] r = rotation;
        double nx = r[0] * x + r[1] * y + r[2] * z + translation[0];
        double ny = r[3] * x + r[4] * y + r[5] * z + translation[1];
        double nz = r[6] * x + r[7] * y + r[8] * z + translation[2];
        out[o] = nx;
        out[o + 1] = ny;
        out[o + 2] = nz;
    }

    /** Maps all #P × 3 points into a new array. */
    public double[] applyAll(double[] points) {
        double[] out = new double[points.length];
        for (int i = 0; i < points.length; i += 3) apply(points, i, out, i);
        return out;
    }

    /** The 3 × 3 linear part R · diag(s), row-major. */
    public double[] linear() {
        double[] m = new double[9];
        for (int r = 0; r < 3; r++) for (int c = 0; c < 3; c++) m[3 * r + c] = rotation[3 * r + c] * scale[c];
        return m;
    }

    /** The 4 × 4 homogeneous matrix, row-major. */
    public double[] matrix4() {
        double[] l = linear();
        return new double[] {l[0], l[1], l[2], translation[0], l[3], l[4], l[5], translation[1], l[6], l[7], l[8],
                translation[2], 0, 0, 0, 1};
    }

    /** The rotation angle of R in radians. */
    public double rotationAngle() {
        double c = (rotation[0] + rotation[4] + rotation[8] - 1) / 2;
        return Math.acos(Math.max(-1, Math.min(1, c)));
    }
}
