package org.facefit.texture;

import boofcv.alg.color.ColorLab;
import boofcv.alg.filter.derivative.DerivativeType;
import boofcv.alg.filter.derivative.GImageDerivativeOps;
import boofcv.struct.border.BorderType;
import boofcv.struct.image.GrayF32;
import java.util.Arrays;

/**
 * An independent person / background classification of a portrait, for measuring, not for filling:
 * which photo pixels show the scene behind the person. It shares nothing with {@link HeadSegmentation}
 * (superpixels seeded by the face, a spatial prior of the head's shape) but the face's pixels: it is the
 * classical flood from the photo's frame (the wall seen at the photo's edges, connected to them through
 * pixels of its colours).
 *
 * <ol>
 *   <li>Work image: the photo box-averaged to at most {@link #WORK_SIDE} pixels on its longer side, in
 *       CIE Lab ({@link ColorLab}).</li>
 *   <li>Frame samples: the work pixels within {@link #FRAME_PX} of the top edge, and of the left and right
 *       edges above the chin (the face's lowest pixel: below it the sides show the body), not in the face.</li>
 *   <li>Their colours: {@link #CLUSTERS} k-means centres (deterministic start: samples spread along the frame).</li>
 *   <li>Background: the pixels reached from the frame samples through 8-connected pixels whose Lab distance to
 *       the nearest centre is below {@link #COLOUR_TOLERANCE} and whose fine-scale texture ({@link #texture}) is at
 *       most {@link #TEXTURE_TOLERANCE} times the median of that centre's frame samples, never through the face.</li>
 * </ol>
 * A frame that shows hair or a shoulder makes the check call those colours background too: it is a
 * pessimistic measure, never the one the fill decides by. The texture bound keeps hair of a wall's colour (white hair
 * on a cream wall, which the colour alone calls background) out of the flood; its price is that a background
 * textured well beyond the frame's own (an in-focus pattern near the head) is not counted.
 */
public final class BackgroundCheck {
    /** Longer side of the work image (pixels). */
    public static final int WORK_SIDE = 320;
    /** Width of the frame strip the background colours are sampled in (work pixels). */
    public static final int FRAME_PX = 3;
    /** Colour centres of the frame. */
    public static final int CLUSTERS = 8;
    /** k-means rounds. */
    public static final int ROUNDS = 10;
    /**
     * A pixel within this Lab distance of a frame colour may be background: about five just-noticeable
     * differences (a JND is about 2.3), room for the wall's shading, less than skin or hair differ from most walls.
     */
    public static final double COLOUR_TOLERANCE = 8.0;

    /**
     * The top strip is not sampled over the head: within the face's columns widened by this share of the face's
     * width on either side (the head with its hair is about twice as wide as the face region at most), a frame that
     * cuts the head shows hair there, not the scene. The wall above the head is still reached by the flood from the
     * strip beside it.
     */
    public static final double HEAD_MARGIN = 0.5;

    /**
     * A pixel is background only if its fine-scale texture ({@link #texture}) is at most this many times the
     * {@link #TEXTURE_QUANTILE} quantile of the frame samples of its colour: white hair on a cream wall has the wall's
     * colour within {@link #COLOUR_TOLERANCE} but strands the wall does not have.
     */
    public static final double TEXTURE_TOLERANCE = 2.0;
    /** The quantile of the frame samples' texture that {@link #TEXTURE_TOLERANCE} multiplies. */
    public static final double TEXTURE_QUANTILE = 0.5;
    /** Added to the texture limit (Sobel units): about an 8-bit photo's quantisation over a work pixel. */
    public static final double TEXTURE_FLOOR = 1.0;

    private BackgroundCheck() {
    }

    /**
     * W·H, true where the check calls the photo pixel background.
     *
     * @param argb   the photo, row-major, top first
     * @param face   W·H, the face region's pixels (never background, and they bound the flood)
     */
    public static boolean[] classify(int[] argb, int w, int h, boolean[] face) {
        int step = Math.max(1, (int) Math.ceil(Math.max(w, h) / (double) WORK_SIDE));
        int ww = (w + step - 1) / step, wh = (h + step - 1) / step, n = ww * wh;
        float[] lab = new float[3 * n];
        boolean[] workFace = new boolean[n];
        double[] px = new double[3];
        int chin = -1, left = Integer.MAX_VALUE, right = -1;
        for (int y = 0; y < wh; y++) {
            for (int x = 0; x < ww; x++) {
                double r = 0, g = 0, b = 0;
                int count = 0, faceCount = 0;
                for (int yy = y * step; yy < Math.min(h, (y + 1) * step); yy++) {
                    for (int xx = x * step; xx < Math.min(w, (x + 1) * step); xx++) {
                        int c = argb[yy * w + xx];
                        r += (c >> 16) & 255;
                        g += (c >> 8) & 255;
                        b += c & 255;
                        count++;
                        if (face[yy * w + xx]) faceCount++;
                    }
                }
                int i = y * ww + x;
                ColorLab.rgbToLab((int) Math.round(r / count), (int) Math.round(g / count), (int) Math.round(b / count), px);
                for (int c = 0; c < 3; c++) lab[3 * i + c] = (float) px[c];
                workFace[i] = faceCount > 0;
                if (workFace[i]) {
                    chin = Math.max(chin, y);
                    left = Math.min(left, x);
                    right = Math.max(right, x);
                }
            }
        }
        if (chin < 0) chin = wh - 1;
        int[] samples = frameSamples(ww, wh, chin, workFace, left, right);
        boolean[] bg = new boolean[n];
        if (samples.length > 0) {
            float[] centres = kMeans(lab, samples);
            float[] texture = texture(argb, w, h, step, ww, wh);
            double[] limit = textureLimits(lab, texture, samples, centres);
            boolean[] near = new boolean[n];
            for (int i = 0; i < n; i++) {
                if (workFace[i]) continue;
                int j = nearest(lab, i, centres);
                near[i] = Math.sqrt(sq(lab, i, centres, j)) < COLOUR_TOLERANCE && texture[i] <= limit[j];
            }
            flood(samples, near, ww, wh, bg);
        }
        boolean[] out = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) out[y * w + x] = bg[(y / step) * ww + x / step] && !face[y * w + x];
        }
        return out;
    }

    private static int[] frameSamples(int ww, int wh, int chin, boolean[] workFace, int left, int right) {
        int[] s = new int[ww * wh];
        int m = 0;
        double margin = right < left ? 0 : HEAD_MARGIN * (right - left + 1);
        for (int y = 0; y < wh; y++) {
            for (int x = 0; x < ww; x++) {
                boolean overHead = x >= left - margin && x <= right + margin;
                boolean top = y < FRAME_PX && !overHead, side = (x < FRAME_PX || x >= ww - FRAME_PX) && y < chin;
                if ((top || side) && !workFace[y * ww + x]) s[m++] = y * ww + x;
            }
        }
        return Arrays.copyOf(s, m);
    }

    /**
     * Per work pixel the fine-scale texture of the photo: the mean Sobel gradient magnitude of its luma (BoofCV, at the
     * photo's own resolution) over the work pixel's step×step photo pixels, then the least of that over the 3×3 work
     * pixels around it. Strands of hair keep it high over an area; a wall or an out-of-focus background is low, and an
     * edge a work pixel or two wide (between two curtain stripes, a shadow's border) drops out by the least.
     */
    static float[] texture(int[] argb, int w, int h, int step, int ww, int wh) {
        GrayF32 luma = new GrayF32(w, h), dx = new GrayF32(w, h), dy = new GrayF32(w, h);
        for (int i = 0; i < w * h; i++) {
            int c = argb[i];
            luma.data[i] = (float) (0.299 * ((c >> 16) & 255) + 0.587 * ((c >> 8) & 255) + 0.114 * (c & 255));
        }
        GImageDerivativeOps.gradient(DerivativeType.SOBEL, luma, dx, dy, BorderType.EXTENDED);
        float[] mean = new float[ww * wh];
        int[] count = new int[ww * wh];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int i = (y / step) * ww + x / step;
                mean[i] += (float) Math.hypot(dx.get(x, y), dy.get(x, y));
                count[i]++;
            }
        }
        for (int i = 0; i < mean.length; i++) mean[i] /= Math.max(1, count[i]);
        // the least over the 3×3 work pixels around: an edge a pixel or two wide (between two stripes) drops out
        float[] out = new float[ww * wh];
        for (int y = 0; y < wh; y++) {
            for (int x = 0; x < ww; x++) {
                float least = Float.POSITIVE_INFINITY;
                for (int yy = Math.max(0, y - 1); yy <= Math.min(wh - 1, y + 1); yy++) {
                    for (int xx = Math.max(0, x - 1); xx <= Math.min(ww - 1, x + 1); xx++) least = Math.min(least, mean[yy * ww + xx]);
                }
                out[y * ww + x] = least;
            }
        }
        return out;
    }

    /**
     * Per colour centre the texture a background pixel of that colour may have: {@link #TEXTURE_TOLERANCE} times the
     * {@link #TEXTURE_QUANTILE} quantile of the texture of the frame samples nearest that centre, plus
     * {@link #TEXTURE_FLOOR}.
     */
    private static double[] textureLimits(float[] lab, float[] texture, int[] samples, float[] centres) {
        int k = centres.length / 3;
        double[] limit = new double[k];
        for (int j = 0; j < k; j++) {
            float[] t = new float[samples.length];
            int m = 0;
            for (int s : samples) if (nearest(lab, s, centres) == j) t[m++] = texture[s];
            if (m == 0) continue;
            Arrays.sort(t, 0, m);
            limit[j] = TEXTURE_TOLERANCE * t[Math.min(m - 1, (int) (TEXTURE_QUANTILE * m))] + TEXTURE_FLOOR;
        }
        return limit;
    }

    private static float[] kMeans(float[] lab, int[] samples) {
        int k = Math.min(CLUSTERS, samples.length);
        float[] c = new float[3 * k];
        for (int j = 0; j < k; j++) System.arraycopy(lab, 3 * samples[(int) ((long) j * samples.length / k)], c, 3 * j, 3);
        double[] sum = new double[3 * k];
        int[] count = new int[k];
        for (int round = 0; round < ROUNDS; round++) {
            Arrays.fill(sum, 0);
            Arrays.fill(count, 0);
            for (int s : samples) {
                int best = nearest(lab, s, c);
                for (int d = 0; d < 3; d++) sum[3 * best + d] += lab[3 * s + d];
                count[best]++;
            }
            for (int j = 0; j < k; j++) if (count[j] > 0) for (int d = 0; d < 3; d++) c[3 * j + d] = (float) (sum[3 * j + d] / count[j]);
        }
        return c;
    }

    private static int nearest(float[] lab, int i, float[] c) {
        int best = 0;
        double bd = Double.POSITIVE_INFINITY;
        for (int j = 0; j < c.length / 3; j++) {
            double d = sq(lab, i, c, j);
            if (d < bd) { bd = d; best = j; }
        }
        return best;
    }

    private static double sq(float[] lab, int i, float[] c, int j) {
        double dl = lab[3 * i] - c[3 * j], da = lab[3 * i + 1] - c[3 * j + 1], db = lab[3 * i + 2] - c[3 * j + 2];
        return dl * dl + da * da + db * db;
    }

    private static void flood(int[] seeds, boolean[] passable, int ww, int wh, boolean[] reached) {
        int[] queue = new int[ww * wh];
        int head = 0, tail = 0;
        for (int s : seeds) {
            if (passable[s] && !reached[s]) {
                reached[s] = true;
                queue[tail++] = s;
            }
        }
        while (head < tail) {
            int i = queue[head++], x = i % ww, y = i / ww;
            for (int dy = -1; dy <= 1; dy++) {
                for (int dx = -1; dx <= 1; dx++) {
                    int xx = x + dx, yy = y + dy;
                    if (xx < 0 || yy < 0 || xx >= ww || yy >= wh) continue;
                    int k = yy * ww + xx;
                    if (reached[k] || !passable[k]) continue;
                    reached[k] = true;
                    queue[tail++] = k;
                }
            }
        }
    }
}
