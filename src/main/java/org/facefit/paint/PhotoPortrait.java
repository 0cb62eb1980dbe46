package org.facefit.paint;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.InterleavedU8;

/**
 * The structural portrait of a photo (the analogy's A): the photo's luminance heavily blurred
 * ({@link PortraitCanvas#SHADING_BLUR} of the eye distance) as the shading estimate, and over it the contour curves
 * from its MediaPipe landmarks — both lid outlines (rings 0), both eyebrows' centre lines (between their upper and
 * lower outlines), the nose's lower outline (98, 97, 2, 326, 327) and the upper and lower lips' outer borders — the
 * reference face's {@code ContourCurve}s but its face border: in a photo the silhouette is where the skin meets hair
 * or background, and a stroke there makes the analogy copy that edge into the texture as a dark line.
 */
public final class PhotoPortrait {
    /** Points a brow's centre line is resampled to. */
    static final int BROW_SAMPLES = 12;

    private PhotoPortrait() {
    }

    /**
     * @param photo the photo (RGB or RGBA)
     * @param xy    its landmarks, x, y in pixels interleaved (at least the 468 mesh points)
     */
    public static InterleavedU8 of(InterleavedU8 photo, double[] xy) {
        MediaPipeRegions mp = MediaPipeRegions.embedded();
        double eye = Math.hypot(xy[2 * 263] - xy[2 * 33], xy[2 * 263 + 1] - xy[2 * 33 + 1]);
        GrayF32 y = ColourPlanes.luminance(ColourPlanes.rgb(photo));
        PortraitCanvas c = new PortraitCanvas(y, eye);
        double w = Math.max(1, PortraitCanvas.STROKE * eye), far = Double.POSITIVE_INFINITY;
        c.stroke(points(xy, mp.ring("rightEyeLower0", "rightEyeUpper0")), true, w, far);
        c.stroke(points(xy, mp.ring("leftEyeLower0", "leftEyeUpper0")), true, w, far);
        c.stroke(browCentre(xy, mp.get("rightEyebrowUpper"), mp.get("rightEyebrowLower")), false, w, far);
        c.stroke(browCentre(xy, mp.get("leftEyebrowUpper"), mp.get("leftEyebrowLower")), false, w, far);
        c.stroke(points(xy, new int[] {98, 97, 2, 326, 327}), false, w, far);
        c.stroke(points(xy, upperLip(mp)), false, w, far);
        c.stroke(points(xy, lowerLip(mp)), false, w, far);
        return c.image();
    }

    /** The upper lip's outer border from corner 61 to corner 291. */
    static int[] upperLip(MediaPipeRegions mp) {
        int[] upper = mp.get("lipsUpperOuter");
        int[] up = new int[upper.length + 2];
        up[0] = 61;
        System.arraycopy(upper, 0, up, 1, upper.length);
        up[up.length - 1] = 291;
        return up;
    }

    /** The lower lip's outer border. */
    static int[] lowerLip(MediaPipeRegions mp) {
        return mp.get("lipsLowerOuter");
    }

    static double[] points(double[] xy, int[] ids) {
        double[] p = new double[2 * ids.length];
        for (int k = 0; k < ids.length; k++) {
            p[2 * k] = xy[2 * ids[k]];
            p[2 * k + 1] = xy[2 * ids[k] + 1];
        }
        return p;
    }

    /** The mean of the two outlines, each resampled by arc length to {@link #BROW_SAMPLES} points. */
    static double[] browCentre(double[] xy, int[] upper, int[] lower) {
        double[] a = resample(points(xy, upper), BROW_SAMPLES), b = resample(points(xy, lower), BROW_SAMPLES);
        double[] out = new double[a.length];
        for (int i = 0; i < a.length; i++) out[i] = (a[i] + b[i]) / 2;
        return out;
    }

    static double[] resample(double[] p, int count) {
        int n = p.length / 2;
        double[] cum = new double[n];
        for (int i = 1; i < n; i++) cum[i] = cum[i - 1] + Math.hypot(p[2 * i] - p[2 * i - 2], p[2 * i + 1] - p[2 * i - 1]);
        double[] out = new double[2 * count];
        int seg = 0;
        for (int k = 0; k < count; k++) {
            double s = cum[n - 1] * k / (count - 1);
            while (seg < n - 2 && cum[seg + 1] < s) seg++;
            double len = cum[seg + 1] - cum[seg];
            double t = len > 0 ? (s - cum[seg]) / len : 0;
            out[2 * k] = p[2 * seg] + t * (p[2 * seg + 2] - p[2 * seg]);
            out[2 * k + 1] = p[2 * seg + 1] + t * (p[2 * seg + 3] - p[2 * seg + 1]);
        }
        return out;
    }
}
