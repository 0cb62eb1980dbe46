package org.facefit.ui.scan;

import java.awt.image.BufferedImage;
import java.util.Arrays;
import java.util.BitSet;
import org.facefit.scanner.Messages;

/**
 * The scan as it builds up, column by column: the cylindrical texture and a false-colour range map,
 * #steps wide and #rows high, laid out like {@code CylindricalScan.texture()} (face in the middle:
 * column c shows step (c + steps/2) mod steps). Columns not received yet stay dark grey. Written from
 * the scan thread, painted on the event thread: methods are synchronized, and painting code draws
 * inside {@code synchronized (preview)}.
 */
public final class ScanPreview {
    /** Colour of a column not received yet. */
    public static final int EMPTY = 0xFF303030;
    /** Colour of a range sample without data. */
    public static final int NO_DATA = 0xFF000000;

    private final int steps;
    private final int rows;
    private final BufferedImage texture;
    private final BufferedImage range;
    private final float[] radius;
    private final BitSet filled = new BitSet();
    private float rMin = Float.POSITIVE_INFINITY;
    private float rMax = Float.NEGATIVE_INFINITY;
    private long version;

    public ScanPreview(int steps, int rows) {
        this.steps = steps;
        this.rows = rows;
        texture = new BufferedImage(steps, rows, BufferedImage.TYPE_INT_RGB);
        range = new BufferedImage(steps, rows, BufferedImage.TYPE_INT_RGB);
        radius = new float[steps * rows];
        Arrays.fill(radius, Float.NaN);
        for (int y = 0; y < rows; y++) {
            for (int x = 0; x < steps; x++) {
                texture.setRGB(x, y, EMPTY);
                range.setRGB(x, y, EMPTY);
            }
        }
    }

    public int steps() { return steps; }
    public int rows() { return rows; }

    /** The image column that shows {@code step}. */
    public int columnOf(int step) {
        return Math.floorMod(step - steps / 2, steps);
    }

    /** Draws one received step (its range profile and texture strip). */
    public synchronized void put(Messages.RangeProfile r, Messages.TextureStrip t) {
        int step = r.step();
        int c = columnOf(step);
        boolean rescale = false;
        for (int y = 0; y < rows && y < r.rows(); y++) {
            float v = r.valid()[y] ? (float) r.radiusMm(y) : Float.NaN;
            radius[y * steps + c] = v;
            if (!Float.isNaN(v)) {
                if (v < rMin) { rMin = v; rescale = true; }
                if (v > rMax) { rMax = v; rescale = true; }
            }
            texture.setRGB(c, y, 0xFF000000 | t.rgb()[y]);
        }
        filled.set(step);
        if (rescale) {
            for (int s = filled.nextSetBit(0); s >= 0; s = filled.nextSetBit(s + 1)) paintRange(columnOf(s));
        } else {
            paintRange(c);
        }
        version++;
    }

    private void paintRange(int c) {
        float span = Math.max(1e-3f, rMax - rMin);
        for (int y = 0; y < rows; y++) {
            float v = radius[y * steps + c];
            range.setRGB(c, y, Float.isNaN(v) ? NO_DATA : ramp((v - rMin) / span));
        }
    }

    /** Far from the axis (the nose) warm, near it cool: a blue–cyan–yellow–red ramp over t in [0, 1]. */
    static int ramp(float t) {
        t = Math.max(0, Math.min(1, t));
        float r = Math.min(1, Math.max(0, 1.5f - Math.abs(4 * t - 3)));
        float g = Math.min(1, Math.max(0, 1.5f - Math.abs(4 * t - 2)));
        float b = Math.min(1, Math.max(0, 1.5f - Math.abs(4 * t - 1)));
        return 0xFF000000 | Math.round(r * 255) << 16 | Math.round(g * 255) << 8 | Math.round(b * 255);
    }

    public synchronized boolean isFilled(int step) { return filled.get(step); }
    public synchronized int filledCount() { return filled.cardinality(); }
    /** Increases with every step drawn (the dialog repaints when it changed). */
    public synchronized long version() { return version; }
    /** The texture image (draw it inside {@code synchronized (this)}). */
    public BufferedImage texture() { return texture; }
    public BufferedImage range() { return range; }
    /** The radius shown at (column, row) in mm, NaN if none. */
    public synchronized double radiusAt(int column, int row) { return radius[row * steps + column]; }
}
