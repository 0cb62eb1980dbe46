package org.facefit.paint;

import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.facefit.texture.SkinStatistics;

import org.facefit.texture.UvRaster;

/**
 * The ten face components in a photo, from its MediaPipe FaceMesh landmarks ({@link MediaPipeRegions}). Inside the
 * face silhouette, its sides moved in by {@value #SILHOUETTE_INSET} of the eye distance, by priority: each eye is
 * the band between its second lid rings ({@code *EyeUpper2}, {@code *EyeLower2}), each eyebrow the band between its
 * upper and lower outlines widened by {@value #BROW_PAD} of the eye distance, the mouth the lips' outer outline
 * widened by {@value #MOUTH_PAD}, the nose the hexagon from {@value #NOSE_TOP} of the eye distance above landmark 168
 * along the eyes' inner corners to the alar corners (98, 327) and the columella (2); then the forehead above the
 * brows' upper outline (or above the eyes' line), the chin below the
 * lower lip by {@value #CHIN_START} of the lip-to-menton distance, and the cheeks left and right of the midline
 * (168 to 152). "Above" and "left" are measured in the face's own frame (the eye line and its normal towards the
 * chin), so a tilted or mirrored photo gets the same components.
 */
public final class PhotoComponents {
    /**
     * The silhouette's sides are moved towards the midline (along the eye line) by this fraction of the eye distance:
     * MediaPipe's outline of a turned head runs over hair, ear and background, which the cheeks would otherwise copy.
     * The top and the bottom stay, so the forehead keeps its full height.
     */
    static final double SILHOUETTE_INSET = 0.12;
    static final double BROW_PAD = 0.12;
    static final double MOUTH_PAD = 0.12;
    static final double CHIN_START = 0.35;
    static final double NOSE_WING = 0.12;
    static final double NOSE_TOP = 0.15;
    /** Chroma distance (robust SDs from the face's median) beyond which a pixel is not skin. */
    static final double SKIN_CHROMA = 4.0;
    /**
     * Luma above the component's own median, in robust SDs of its luma, beyond which a pixel of a skin component
     * or a brow is a highlight rather than its texture.
     */
    static final double HIGHLIGHT = 2.5;
    private static final java.util.Set<FaceComponent> SKIN = java.util.EnumSet.of(FaceComponent.FOREHEAD,
            FaceComponent.NOSE, FaceComponent.LEFT_CHEEK, FaceComponent.RIGHT_CHEEK, FaceComponent.CHIN);
    /** The components whose highlights are left out: the skin components and the brows (eyes and lips keep theirs). */
    static final java.util.Set<FaceComponent> HIGHLIGHT_CHECKED = java.util.EnumSet.of(FaceComponent.FOREHEAD,
            FaceComponent.NOSE, FaceComponent.LEFT_CHEEK, FaceComponent.RIGHT_CHEEK, FaceComponent.CHIN,
            FaceComponent.LEFT_EYEBROW, FaceComponent.RIGHT_EYEBROW);

    private PhotoComponents() {
    }

    /**
     * @param xy     landmark x, y in pixels interleaved, at least the 468 mesh points
     * @param margin overlap margin in pixels
     */
    public static ComponentMasks of(double[] xy, int width, int height, int margin) {
        return of(xy, width, height, margin, null, null);
    }

    /**
     * The components of a photo with its colours: the forehead also takes the hair above it ({@link PhotoHair}: the
     * pixels above the brows that look like the cap just above the face outline and are connected to it, inside or
     * outside the outline) and the {@code person} pixels above the eye line outside the silhouette, so that the
     * texture's scalp is painted from them; the skin components (forehead, nose, cheeks, chin) leave out the pixels
     * whose chroma is far from the face's skin ({@link #SKIN_CHROMA} robust SDs: a collar, background inside the
     * outline), and they and the brows leave out their highlights (brighter than their own luma median by
     * {@link #HIGHLIGHT} robust SDs: specular spots, white hair over a temple).
     *
     * @param photo  the photo, null for the landmarks alone
     * @param person per pixel whether it shows the person rather than background (row-major), null for none
     */
    public static ComponentMasks of(double[] xy, int width, int height, int margin, InterleavedU8 photo, boolean[] person) {
        FaceFrame f = FaceFrame.of(xy);
        MediaPipeRegions mp = MediaPipeRegions.embedded();
        int n = width * height;
        double d = f.eyeDistance();
        boolean[] face = silhouette(xy, mp.get("silhouette"), f, width, height);
        int[] labels = new int[n];
        java.util.Arrays.fill(labels, ComponentMasks.NONE);
        paint(labels, face, polygon(xy, mp.ring("rightEyeLower2", "rightEyeUpper2"), width, height), FaceComponent.RIGHT_EYE);
        paint(labels, face, polygon(xy, mp.ring("leftEyeLower2", "leftEyeUpper2"), width, height), FaceComponent.LEFT_EYE);
        int browPad = (int) Math.round(BROW_PAD * d);
        paint(labels, face, grow(polygon(xy, mp.ring("rightEyebrowUpper", "rightEyebrowLower"), width, height), width, height,
                browPad), FaceComponent.RIGHT_EYEBROW);
        paint(labels, face, grow(polygon(xy, mp.ring("leftEyebrowUpper", "leftEyebrowLower"), width, height), width, height,
                browPad), FaceComponent.LEFT_EYEBROW);
        paint(labels, face, grow(polygon(xy, mp.ring("lipsLowerOuter", "lipsUpperOuter"), width, height), width, height,
                (int) Math.round(MOUTH_PAD * d)), FaceComponent.MOUTH);
        paint(labels, face, nose(xy, f, width, height), FaceComponent.NOSE);
        int[] browTop = concat(mp.get("rightEyebrowUpper"), mp.get("leftEyebrowUpper"));
        double[] bu = new double[browTop.length], bv = new double[browTop.length];
        for (int k = 0; k < browTop.length; k++) {
            bu[k] = f.u(xy[2 * browTop[k]], xy[2 * browTop[k] + 1]);
            bv[k] = f.v(xy[2 * browTop[k]], xy[2 * browTop[k] + 1]);
        }
        sortBy(bu, bv);
        double chinV = f.v(xy[2 * 17], xy[2 * 17 + 1]);
        chinV += CHIN_START * (f.v(xy[2 * 152], xy[2 * 152 + 1]) - chinV);
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                int i = y * width + x;
                if (!face[i] || labels[i] != ComponentMasks.NONE) continue;
                double px = x + 0.5, py = y + 0.5, u = f.u(px, py), v = f.v(px, py);
                FaceComponent c;
                if (v < interpolate(bu, bv, u) || v < 0) c = FaceComponent.FOREHEAD;
                else if (v > chinV) c = FaceComponent.CHIN;
                else c = f.leftOfMidline(px, py) ? FaceComponent.LEFT_CHEEK : FaceComponent.RIGHT_CHEEK;
                labels[i] = c.ordinal();
            }
        }
        boolean[] allowed = face.clone();
        if (photo == null) return new ComponentMasks(width, height, labels, margin, allowed);
        boolean[] above = new boolean[n];
        for (int i = 0; i < n; i++) {
            double px = i % width + 0.5, py = i / width + 0.5;
            above[i] = f.v(px, py) < interpolate(bu, bv, f.u(px, py));
        }
        boolean[] hair = PhotoHair.of(photo, xy, f, face, above, person);
        boolean[] off = offSkin(photo, face, labels, hair);
        for (int i = 0; i < n; i++) {
            int l = labels[i];
            boolean fore = l == FaceComponent.FOREHEAD.ordinal() || (l == ComponentMasks.NONE && !face[i]);
            if (hair[i] && fore) {
                labels[i] = FaceComponent.FOREHEAD.ordinal();
                allowed[i] = true;
            } else if (off[i]) {
                labels[i] = ComponentMasks.NONE;
                allowed[i] = false;
            } else if (person != null && person[i] && !face[i] && f.v(i % width + 0.5, i / width + 0.5) < 0) {
                labels[i] = FaceComponent.FOREHEAD.ordinal();
                allowed[i] = true;
            }
        }
        return new ComponentMasks(width, height, labels, margin, allowed);
    }

    /**
     * Pixels of the skin components and the brows that are not the component's own texture: in a skin component a
     * colour far from the face's skin ({@link #SKIN_CHROMA} robust SDs in chroma: a collar, background inside the
     * outline); in any of them (hair pixels aside) a highlight, brighter than the component's own luma median by
     * {@link #HIGHLIGHT} of its robust SD (specular spots on the nose, white hair over a temple). The bound is relative
     * to each component's luminance distribution, so a darker or brighter photo gets the same cut.
     */
    private static boolean[] offSkin(InterleavedU8 photo, boolean[] face, int[] labels, boolean[] hair) {
        SkinStatistics skin = SkinStatistics.of(photo, face);
        boolean[] off = new boolean[face.length];
        if (skin == null) return off;
        int w = photo.width;
        for (int i = 0; i < face.length; i++) {
            int l = labels[i];
            if (face[i] && l != ComponentMasks.NONE && SKIN.contains(FaceComponent.values()[l]) && !hair[i]) {
                off[i] = skin.chromaDistance(Rgba.get(photo, i % w, i / w)) > SKIN_CHROMA;
            }
        }
        for (FaceComponent c : HIGHLIGHT_CHECKED) {
            double[] y = stats(photo, labels, hair, off, c, false), s = stats(photo, labels, hair, off, c, true);
            if (y == null) continue;
            for (int i = 0; i < face.length; i++) {
                if (labels[i] != c.ordinal() || hair[i]) continue;
                double l = luma(photo, i);
                off[i] |= l > y[0] + HIGHLIGHT * y[1] || (l > y[0] && saturation(photo, i) < s[0] - HIGHLIGHT * s[1]);
            }
        }
        return off;
    }

    /**
     * Median and robust SD (1.4826·MAD, at least {@link SkinStatistics#MIN_SIGMA} for luma) of a component's luma, or
     * of its {@link #saturation}, over its pixels that are neither hair nor already off-skin; null if none.
     */
    static double[] stats(InterleavedU8 photo, int[] labels, boolean[] hair, boolean[] off, FaceComponent c, boolean sat) {
        int k = 0;
        for (int i = 0; i < labels.length; i++) if (labels[i] == c.ordinal() && !hair[i] && !off[i]) k++;
        if (k == 0) return null;
        double[] v = new double[k];
        k = 0;
        for (int i = 0; i < labels.length; i++) {
            if (labels[i] == c.ordinal() && !hair[i] && !off[i]) v[k++] = sat ? saturation(photo, i) : luma(photo, i);
        }
        java.util.Arrays.sort(v);
        double med = v[v.length / 2];
        for (int i = 0; i < v.length; i++) v[i] = Math.abs(v[i] - med);
        java.util.Arrays.sort(v);
        double sd = SkinStatistics.MAD_TO_SIGMA * v[v.length / 2];
        return new double[] {med, sat ? Math.max(1e-3, sd) : Math.max(SkinStatistics.MIN_SIGMA, sd)};
    }

    /**
     * Chroma per unit luma, |(Cb, Cr) − grey| / max(Y, 1): a specular highlight adds the light's (near white) colour
     * to the skin's (the dichromatic reflection model), so it is paler than the skin at any brightness, where a
     * shadow keeps the skin's ratio.
     */
    static double saturation(InterleavedU8 photo, int i) {
        double[] c = SkinStatistics.ycbcr(Rgba.get(photo, i % photo.width, i / photo.width), new double[3]);
        return Math.hypot(c[1] - 128, c[2] - 128) / Math.max(1, c[0]);
    }

    private static double luma(InterleavedU8 photo, int i) {
        return SkinStatistics.luma(Rgba.get(photo, i % photo.width, i / photo.width));
    }

    private static boolean[] nose(double[] xy, FaceFrame f, int width, int height) {
        double d = f.eyeDistance();
        double[] top = f.offset(xy[2 * 168], xy[2 * 168 + 1], 0, -NOSE_TOP * d);
        double[] px = new double[6], py = new double[6];
        px[0] = top[0];
        py[0] = top[1];
        px[1] = 0.6 * xy[2 * 168] + 0.4 * xy[2 * 362];
        py[1] = 0.6 * xy[2 * 168 + 1] + 0.4 * xy[2 * 362 + 1];
        double[] wl = f.offset(xy[2 * 327], xy[2 * 327 + 1], NOSE_WING * d, 0);
        double[] bottom = f.offset(xy[2 * 2], xy[2 * 2 + 1], 0, 0.03 * d);
        double[] wr = f.offset(xy[2 * 98], xy[2 * 98 + 1], -NOSE_WING * d, 0);
        px[2] = wl[0];
        py[2] = wl[1];
        px[3] = bottom[0];
        py[3] = bottom[1];
        px[4] = wr[0];
        py[4] = wr[1];
        px[5] = 0.6 * xy[2 * 168] + 0.4 * xy[2 * 133];
        py[5] = 0.6 * xy[2 * 168 + 1] + 0.4 * xy[2 * 133 + 1];
        boolean[] m = new boolean[width * height];
        UvRaster.polygon(px, py, width, height, m);
        return m;
    }

    private static void paint(int[] labels, boolean[] face, boolean[] region, FaceComponent c) {
        for (int i = 0; i < labels.length; i++) {
            if (region[i] && face[i] && labels[i] == ComponentMasks.NONE) labels[i] = c.ordinal();
        }
    }

    static boolean[] polygon(double[] xy, int[] ids, int width, int height) {
        double[] xs = new double[ids.length], ys = new double[ids.length];
        for (int k = 0; k < ids.length; k++) {
            xs[k] = xy[2 * ids[k]];
            ys[k] = xy[2 * ids[k] + 1];
        }
        boolean[] m = new boolean[width * height];
        UvRaster.polygon(xs, ys, width, height, m);
        return m;
    }

    private static boolean[] grow(boolean[] m, int width, int height, int r) {
        boofcv.struct.image.GrayU8 g = new boofcv.struct.image.GrayU8(width, height);
        for (int i = 0; i < m.length; i++) g.data[i] = (byte) (m[i] ? 1 : 0);
        g = MaskOps.dilate(g, r, null);
        boolean[] out = new boolean[m.length];
        for (int i = 0; i < m.length; i++) out[i] = g.data[i] != 0;
        return out;
    }

    /** The silhouette with every point moved towards the midline by {@link #SILHOUETTE_INSET} (at most half its u). */
    private static boolean[] silhouette(double[] xy, int[] ids, FaceFrame f, int width, int height) {
        double[] xs = new double[ids.length], ys = new double[ids.length];
        for (int k = 0; k < ids.length; k++) {
            double x = xy[2 * ids[k]], y = xy[2 * ids[k] + 1], u = f.u(x, y);
            double[] p = f.offset(x, y, -Math.signum(u) * Math.min(Math.abs(u) / 2, SILHOUETTE_INSET * f.eyeDistance()), 0);
            xs[k] = p[0];
            ys[k] = p[1];
        }
        boolean[] m = new boolean[width * height];
        UvRaster.polygon(xs, ys, width, height, m);
        return m;
    }

    private static int[] concat(int[] a, int[] b) {
        int[] out = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        return out;
    }

    private static void sortBy(double[] keys, double[] values) {
        Integer[] order = new Integer[keys.length];
        for (int i = 0; i < order.length; i++) order[i] = i;
        java.util.Arrays.sort(order, (a, b) -> Double.compare(keys[a], keys[b]));
        double[] k = keys.clone(), v = values.clone();
        for (int i = 0; i < order.length; i++) {
            keys[i] = k[order[i]];
            values[i] = v[order[i]];
        }
    }

    /** Piecewise-linear through (keys, values), constant beyond the ends. */
    private static double interpolate(double[] keys, double[] values, double x) {
        if (x <= keys[0]) return values[0];
        for (int i = 1; i < keys.length; i++) {
            if (x <= keys[i]) {
                double t = (x - keys[i - 1]) / Math.max(1e-9, keys[i] - keys[i - 1]);
                return values[i - 1] + t * (values[i] - values[i - 1]);
            }
        }
        return values[values.length - 1];
    }
}
