package org.facefit.scanner;

import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;

import java.util.Arrays;

/**
 * A 360° scan as a cylindrical map: {@code steps} columns (angles) by {@code rows} rows (heights).
 * Column s looks along θ = 2π·s/steps, measured from +z (the face) towards +x; row r is at height
 * y = yMax − (r + ½)·(yMax − yMin)/rows (row 0 on top). A sample is a radius from the vertical axis
 * in mm (NaN where the scanner saw nothing) and an RGB colour — the range data and the 360° texture
 * of a rotating-arm head scanner (FaceFit paper §3).
 *
 * <p>Arrays are row-major: index {@code r * steps + s}.
 */
public final class CylindricalScan {
    private final int steps;
    private final int rows;
    private final double yMinMm;
    private final double yMaxMm;
    private final float[] radiusMm;
    private final int[] rgb;

    public CylindricalScan(int steps, int rows, double yMinMm, double yMaxMm) {
        if (steps < 1 || rows < 1) throw new IllegalArgumentException("scan of " + steps + " x " + rows);
        if (!(yMaxMm > yMinMm)) throw new IllegalArgumentException("yMax " + yMaxMm + " <= yMin " + yMinMm);
        this.steps = steps;
        this.rows = rows;
        this.yMinMm = yMinMm;
        this.yMaxMm = yMaxMm;
        this.radiusMm = new float[steps * rows];
        Arrays.fill(radiusMm, Float.NaN);
        this.rgb = new int[steps * rows];
    }

    public int steps() { return steps; }
    public int rows() { return rows; }
    public double yMinMm() { return yMinMm; }
    public double yMaxMm() { return yMaxMm; }
    /** Live radii (mm, NaN = invalid), #rows × #steps row-major. */
    public float[] radiusMm() { return radiusMm; }
    /** Live colours (0xRRGGBB), #rows × #steps row-major. */
    public int[] rgb() { return rgb; }

    public double theta(int step) {
        return 2 * Math.PI * step / steps;
    }

    public double y(int row) {
        return yMaxMm - (row + 0.5) * (yMaxMm - yMinMm) / rows;
    }

    public double radius(int step, int row) {
        return radiusMm[row * steps + step];
    }

    public boolean valid(int step, int row) {
        return !Float.isNaN(radiusMm[row * steps + step]);
    }

    public int color(int step, int row) {
        return rgb[row * steps + step];
    }

    public void set(int step, int row, double r, int color) {
        radiusMm[row * steps + step] = (float) r;
        rgb[row * steps + step] = color & 0xFFFFFF;
    }

    /** The range profile of one column as the protocol sends it (radii quantised to 0.01 mm). */
    public Messages.RangeProfile profile(int step) {
        boolean[] valid = new boolean[rows];
        int[] counts = new int[rows];
        for (int r = 0; r < rows; r++) {
            double v = radius(step, r);
            long c = Math.round(v / Messages.RADIUS_UNIT_MM);
            valid[r] = !Double.isNaN(v) && c >= 0 && c <= 0xFFFF;
            counts[r] = valid[r] ? (int) c : 0;
        }
        return new Messages.RangeProfile(step, rows, valid, counts);
    }

    /** The texture strip of one column. */
    public Messages.TextureStrip strip(int step) {
        int[] c = new int[rows];
        for (int r = 0; r < rows; r++) c[r] = color(step, r);
        return new Messages.TextureStrip(step, rows, c);
    }

    /** Writes a received column into this map. */
    public void put(Messages.RangeProfile p) {
        for (int r = 0; r < rows; r++) radiusMm[r * steps + p.step()] = (float) p.radiusMm(r);
    }

    public void put(Messages.TextureStrip t) {
        for (int r = 0; r < rows; r++) rgb[r * steps + t.step()] = t.rgb()[r] & 0xFFFFFF;
    }

    /** Number of valid samples. */
    public int validCount() {
        int n = 0;
        for (float v : radiusMm) if (!Float.isNaN(v)) n++;
        return n;
    }

    /** The valid samples as 3D points (mm, scanner frame), #P × 3 flat; colours into {@code colorsOut} if non-null (#P). */
    public double[] points(int[] colorsOut) {
        double[] p = new double[3 * validCount()];
        int k = 0;
        for (int r = 0; r < rows; r++) {
            for (int s = 0; s < steps; s++) {
                double rad = radius(s, r);
                if (Double.isNaN(rad)) continue;
                double t = theta(s);
                if (colorsOut != null) colorsOut[k] = color(s, r);
                p[3 * k] = rad * Math.sin(t);
                p[3 * k + 1] = y(r);
                p[3 * k + 2] = rad * Math.cos(t);
                k++;
            }
        }
        return p;
    }

    /**
     * The 360° texture, #steps wide and #rows high, with the face in the middle: image column c shows
     * step (c + steps/2) mod steps, so θ runs from −180° at the left edge to +180° at the right.
     */
    public InterleavedU8 texture() {
        InterleavedU8 img = Rgba.create(steps, rows);
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < steps; c++) {
                Rgba.set(img, c, r, 0xFF000000 | color(stepOfColumn(c), r));
            }
        }
        return img;
    }

    /** The step shown by column c of {@link #texture()}. */
    public int stepOfColumn(int c) {
        return Math.floorMod(c + steps / 2, steps);
    }
}
