package org.facefit.texture;

import java.util.Arrays;

/**
 * Hair for the holes of the rest of the head above the mouth when the person has hair: each hole pixel
 * takes the colour of a hair pixel of the photo, so the top and back of the head show the person's hair
 * (its colour and its strands) instead of a smooth blend that reads as bald skin.
 *
 * <p>Hair pixels are the kept rest-of-head pixels above the cut that are not skin ({@link SkinStatistics}:
 * chroma or luma beyond the rule's bounds). The person has hair when they are at least {@link #MIN_HAIR_SHARE}
 * of the kept pixels above the cut. A breadth-first search from the hair pixels through the holes
 * (8-neighbourhood) gives each hole pixel p its nearest hair pixel q; p copies the pixel reflected across
 * q, q + (q − p), when that is hair (the strands continue mirrored across the hair's edge), else the first
 * hair pixel at q + (q − p)/2, /4, …, else q itself.
 */
public final class HairFill {
    /** The kept pixels above the cut must be at least this share hair for the person to count as having hair. */
    public static final double MIN_HAIR_SHARE = 0.25;
    /**
     * The hair's colour is measured within this many face radii (√(face pixels / π)) of the face's pixels: about
     * the width of a hairline band on a portrait (hair above the forehead, at the temples).
     */
    public static final double BAND = 0.15;

    private HairFill() {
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
