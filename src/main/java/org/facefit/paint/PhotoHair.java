package org.facefit.paint;

import boofcv.struct.image.InterleavedU8;
import java.util.ArrayDeque;
import org.facefit.image.Rgba;
import org.facefit.texture.SkinStatistics;

/**
 * The hair (or scalp) of a photo above the brows, found from its own colour: the pixels that look like the hair
 * at the top of the face outline and are connected to it. A person/background segmentation may call light hair in
 * front of a light or busy background "background"; this asks only whether a pixel looks like that hair.
 * <ol>
 *   <li>Seeds: the pixels near the top of the (uninset) MediaPipe silhouette, inside it and less than
 *       {@value #CAP_DEPTH} eye distances below its highest point (the outline's top runs over the hairline, often
 *       into the hair at its corners), plus the segmentation's person pixels outside it at most {@value #CAP_DEPTH}
 *       eye distances above that point and {@value #CAP_HALF_WIDTH} across from the eyes' centre, that are not skin:
 *       chroma beyond {@link PhotoComponents#SKIN_CHROMA} robust SDs of the face's, or luma beyond {@value #SEED_LUMA}
 *       ({@link SkinStatistics} of the face). Fewer than {@value #MIN_SEEDS}: no hair (a bald head, or hair the
 *       colour of skin, which the skin tests keep anyway).</li>
 *   <li>Colour model: robust YCbCr statistics of the seeds (medians and 1.4826·MAD).</li>
 *   <li>Hair: the pixels whose chroma lies within {@value #HAIR_CHROMA} robust SDs of the model (luma is free:
 *       hair runs from shadow to sheen), above the brows, inside the head's superellipse |u/A|⁴ + |v/B|⁴ ≤ 1 round
 *       the eyes' centre (A: the silhouette's widest point plus {@value #SIDE_PAD} eye distances; B: its top plus
 *       {@value #TOP_PAD}), 4-connected to a seed through such pixels. Chroma separates grey or white hair from a
 *       coloured wall or curtain; connectivity and the superellipse keep like-coloured patches elsewhere out.</li>
 * </ol>
 * Lengths are in eye distances of {@link FaceFrame}, so the rule does not depend on the photo's size or turn.
 */
final class PhotoHair {
    static final double CAP_DEPTH = 0.5;
    static final double CAP_HALF_WIDTH = 0.6;
    static final double HAIR_CHROMA = 2.5;
    static final double SIDE_PAD = 0.3;
    static final double TOP_PAD = 1.0;
    /** Luma distance from the skin's median (robust SDs) beyond which a cap pixel is not skin. */
    static final double SEED_LUMA = 3.0;
    /** Fewer seed pixels than this (a bald head, hair cut off by the photo) give no hair. */
    static final int MIN_SEEDS = 20;

    private PhotoHair() {
    }

    /**
     * @param face    the face silhouette, its sides inset (row-major)
     * @param above   per pixel whether it lies above the brows (or above the eye line beside them)
     * @param person  a person segmentation (row-major), or null
     * @return per pixel (row-major) whether it is hair connected to the cap above the face; all false when the
     *         cap has no pixels in the photo
     */
    static boolean[] of(InterleavedU8 photo, double[] xy, FaceFrame f, boolean[] face, boolean[] above, boolean[] person) {
        int w = photo.width, h = photo.height, n = w * h;
        double d = f.eyeDistance();
        double top = Double.POSITIVE_INFINITY, side = 0;
        for (int i : MediaPipeRegions.embedded().get("silhouette")) {
            top = Math.min(top, f.v(xy[2 * i], xy[2 * i + 1]));
            side = Math.max(side, Math.abs(f.u(xy[2 * i], xy[2 * i + 1])));
        }
        SkinStatistics skin = SkinStatistics.of(photo, face);
        boolean[] outline = PhotoComponents.polygon(xy, MediaPipeRegions.embedded().get("silhouette"), w, h);
        boolean[] seed = new boolean[n];
        boolean[] box = new boolean[n];
        int seeds = 0;
        for (int i = 0; i < n; i++) {
            double x = i % w + 0.5, y = i / w + 0.5, u = f.u(x, y), v = f.v(x, y);
            double eu = u / (side + SIDE_PAD * d), ev = v / (TOP_PAD * d - top);
            box[i] = above[i] && eu * eu * eu * eu + ev * ev * ev * ev <= 1;
            boolean inside = outline[i] && v < top + CAP_DEPTH * d;
            boolean outside = !outline[i] && person != null && person[i] && v >= top - CAP_DEPTH * d
                    && Math.abs(u) <= CAP_HALF_WIDTH * d;
            seed[i] = box[i] && (inside || outside) && skin != null && notSkin(skin, Rgba.get(photo, i % w, i / w));
            if (seed[i]) seeds++;
        }
        boolean[] hair = new boolean[n];
        if (seeds < MIN_SEEDS) return hair;
        SkinStatistics model = SkinStatistics.of(photo, seed);
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int i = 0; i < n; i++) {
            if (seed[i] && like(model, Rgba.get(photo, i % w, i / w))) {
                hair[i] = true;
                queue.add(i);
            }
        }
        int[] step = {-1, 1, -w, w};
        while (!queue.isEmpty()) {
            int i = queue.poll();
            for (int s : step) {
                int j = i + s;
                if (j < 0 || j >= n || hair[j] || !box[j]) continue;
                if ((s == -1 || s == 1) && j / w != i / w) continue;
                if (!like(model, Rgba.get(photo, j % w, j / w))) continue;
                hair[j] = true;
                queue.add(j);
            }
        }
        return hair;
    }

    /** Far from the face's skin: chroma beyond {@link PhotoComponents#SKIN_CHROMA} SDs or luma beyond {@value #SEED_LUMA}. */
    private static boolean notSkin(SkinStatistics skin, int argb) {
        return skin.chromaDistance(argb) > PhotoComponents.SKIN_CHROMA || skin.lumaDistance(argb) > SEED_LUMA;
    }

    private static boolean like(SkinStatistics model, int argb) {
        return model.chromaDistance(argb) <= HAIR_CHROMA;
    }
}
