package org.facefit.texture;

import boofcv.alg.filter.blur.BlurImageOps;
import boofcv.alg.filter.derivative.DerivativeType;
import boofcv.alg.filter.derivative.GImageDerivativeOps;
import boofcv.struct.border.BorderType;
import boofcv.struct.image.GrayF32;
import java.util.Arrays;

/**
 * Hair for the holes of the rest of the head above the mouth when the person has hair: each hole pixel
 * takes the colour of a hair pixel of the photo, so the top and back of the head show the person's hair
 * (its colour and its strands) instead of a smooth blend that reads as bald skin.
 *
 * <p>Hair candidates are the kept rest-of-head pixels above the cut that are not skin ({@link SkinStatistics}:
 * chroma or luma beyond the rule's bounds) or that lie on the cap ({@link #CAP_TOP}) and are textured like hair
 * ({@link #evidence}: blond or grey hair can have skin's chroma, but not its smoothness); hair is the candidates of
 * the hairline's colour. The person has hair when hair is at least {@link #MIN_HAIR_SHARE} of the kept pixels on the
 * cap: the evidence is weighed where a head shows hair or a bald scalp, not over the forehead, temples and ears down
 * to the cut, whose skin outweighed a thin band of hair. A breadth-first search from the hair pixels through the holes
 * (8-neighbourhood) gives each hole pixel p its nearest hair pixel q; p copies the pixel reflected across
 * q, q + (q − p), when that is hair (the strands continue mirrored across the hair's edge), else the first
 * hair pixel at q + (q − p)/2, /4, …, else q itself.
 */
public final class HairFill {
    /** The kept pixels on the cap must be at least this share hair for the person to count as having hair. */
    public static final double MIN_HAIR_SHARE = 0.25;
    /**
     * The hair's colour is measured within this many face radii (√(face pixels / π)) of the face's pixels: about
     * the width of a hairline band on a portrait (hair above the forehead, at the temples).
     */
    public static final double BAND = 0.15;

    /**
     * A pixel is textured like hair when its fine-scale gradient energy is at least this many times the face's median
     * (strands of hair against skin's smooth shading; a bald scalp is as smooth as the forehead).
     */
    public static final double HAIR_TEXTURE_RATIO = 1.5;
    /**
     * The texture is the mean Sobel gradient magnitude of the photo's luma over a square of this many face radii
     * (about a strand's spacing on a portrait), at least 3 pixels.
     */
    public static final double TEXTURE_WINDOW = 0.04;
    /**
     * The evidence for hair is measured on the cap: the pixels above cy − CAP_TOP·b of the face ellipse (centroid cy,
     * half-height b = 2σy of the face's pixels), above the ears, where a head shows either hair or a bald scalp.
     */
    public static final double CAP_TOP = 0.6;

    /**
     * The evidence for hair.
     *
     * @param textured W·H, true where the photo is textured like hair ({@link #HAIR_TEXTURE_RATIO})
     * @param cap      W·H, true above cy − {@link #CAP_TOP}·b
     */
    public record Evidence(boolean[] textured, boolean[] cap) {
        /**
         * The share of {@code kept}'s cap pixels that are {@code hair}; 0 when the cap has no kept pixel.
         */
        public double share(boolean[] hair, boolean[] kept) {
            int k = 0, hk = 0;
            for (int i = 0; i < cap.length; i++) {
                if (!cap[i] || !kept[i]) continue;
                k++;
                if (hair[i]) hk++;
            }
            return k == 0 ? 0 : hk / (double) k;
        }
    }

    private HairFill() {
    }

    /** The texture and the cap of a photo {@code argb} (W·H) with the face's pixels {@code face}. */
    public static Evidence evidence(int[] argb, int w, int h, boolean[] face) {
        int n = w * h, nf = 0;
        double sy = 0, syy = 0;
        for (int i = 0; i < n; i++) {
            if (!face[i]) continue;
            double y = i / w + 0.5;
            sy += y;
            syy += y * y;
            nf++;
        }
        boolean[] textured = new boolean[n], cap = new boolean[n];
        if (nf == 0) return new Evidence(textured, cap);
        double cy = sy / nf, b = 2 * Math.sqrt(Math.max(0, syy / nf - cy * cy));
        for (int i = 0; i < n; i++) cap[i] = i / w + 0.5 < cy - CAP_TOP * b;
        GrayF32 luma = new GrayF32(w, h), dx = new GrayF32(w, h), dy = new GrayF32(w, h);
        for (int i = 0; i < n; i++) {
            int c = argb[i];
            luma.data[i] = (float) (0.299 * ((c >> 16) & 255) + 0.587 * ((c >> 8) & 255) + 0.114 * (c & 255));
        }
        GImageDerivativeOps.gradient(DerivativeType.SOBEL, luma, dx, dy, BorderType.EXTENDED);
        GrayF32 mag = new GrayF32(w, h), mean = new GrayF32(w, h);
        for (int i = 0; i < n; i++) mag.data[i] = (float) Math.hypot(dx.data[i], dy.data[i]);
        int r = Math.max(1, (int) Math.round(TEXTURE_WINDOW * Math.sqrt(nf / Math.PI) / 2));
        BlurImageOps.mean(mag, mean, r, null, null);
        float[] faceMag = new float[nf];
        for (int i = 0, k = 0; i < n; i++) if (face[i]) faceMag[k++] = mean.data[i];
        Arrays.sort(faceMag);
        double ref = faceMag[nf / 2];
        for (int i = 0; i < n; i++) textured[i] = !face[i] && mean.data[i] >= HAIR_TEXTURE_RATIO * ref;
        return new Evidence(textured, cap);
    }

    /**
     * Fills the reachable {@code hole} pixels of every image in {@code images} (the same copy in each) from the
     * {@code hair} pixels; returns W·H, true where a pixel was filled.
     */
    public static boolean[] fill(int[][] images, int w, int h, boolean[] hair, boolean[] hole) {
        int n = w * h;
        int[] source = new int[n];
        Arrays.fill(source, -1);
        int[] queue = new int[n];
        int head = 0, tail = 0;
        for (int i = 0; i < n; i++) {
            if (hair[i]) {
                source[i] = i;
                queue[tail++] = i;
            }
        }
        boolean[] filled = new boolean[n];
        while (head < tail) {
            int i = queue[head++], x = i % w, y = i / w;
            for (int dy = -1; dy <= 1; dy++) {
                for (int dx = -1; dx <= 1; dx++) {
                    int xx = x + dx, yy = y + dy;
                    if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                    int k = yy * w + xx;
                    if (!hole[k] || source[k] >= 0) continue;
                    source[k] = source[i];
                    filled[k] = true;
                    queue[tail++] = k;
                }
            }
        }
        for (int p = 0; p < n; p++) {
            if (!filled[p]) continue;
            int q = source[p], from = q;
            int px = p % w, py = p / w, qx = q % w, qy = q / w;
            for (double f = 1; f >= 1.0 / 64; f /= 2) {
                int rx = (int) Math.round(qx + f * (qx - px)), ry = (int) Math.round(qy + f * (qy - py));
                if (rx < 0 || ry < 0 || rx >= w || ry >= h) continue;
                if (hair[ry * w + rx]) {
                    from = ry * w + rx;
                    break;
                }
            }
            for (int[] image : images) image[p] = image[from];
        }
        return filled;
    }
}
