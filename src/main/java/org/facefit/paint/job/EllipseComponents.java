package org.facefit.paint.job;

import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.util.ArrayList;
import java.util.List;
import org.facefit.facespace.FaceRegion;
import org.facefit.mesh.Mesh;
import org.facefit.paint.AnalogyCancelledException;
import org.facefit.paint.AnalogyMonitor;
import org.facefit.paint.AnalogyResult;
import org.facefit.paint.ComponentPainter;
import org.facefit.texture.UvRaster;

/**
 * A stand-in painting: the ten face components of the crafting paper's §4 as covariance ellipses ({@link Ellipse}) —
 * in the photo around groups of its MediaPipe landmarks (clipped to the face oval), on the face around the reference
 * model's region vertices (both eyes, brows and cheeks split at the face's mid-plane x = 0, +x the subject's left)
 * seen from the front —
 * painted by {@link ComponentPainter} between the portraits {@link LuminancePortrait} (A, A′) and {@link FrontShading}
 * (B), then baked into the face's texture ({@link TextureBake}). Components are listed subject-left first.
 */
public final class EllipseComponents implements FacePaint {
    /** Source ellipses: SD multiple and margin (px) around the photo's landmark groups. */
    static final double SOURCE_K = 1.6, SOURCE_MARGIN = 1;
    /** Target ellipses: SD multiple around the face's region vertices. */
    static final double TARGET_K = 2.0;
    /** Overlap of neighbouring target regions for the blending, pixels. */
    static final int TARGET_MARGIN = 3;
    /** The components whose painted mean colour is the texture's base (skin). */
    static final List<String> SKIN = List.of("forehead", "left-cheek", "right-cheek");

    /** One component: its MediaPipe landmarks and its reference region with the side (+1 left, −1 right, 0 both). */
    record Part(String name, int[] mediapipe, FaceRegion region, int side) {
    }

    static final List<Part> PARTS = List.of(
            new Part("left-eye", new int[] {263, 249, 390, 373, 374, 380, 381, 382, 362, 398, 384, 385, 386, 387, 388, 466},
                    FaceRegion.EYES, 1),
            new Part("right-eye", new int[] {33, 7, 163, 144, 145, 153, 154, 155, 133, 173, 157, 158, 159, 160, 161, 246},
                    FaceRegion.EYES, -1),
            new Part("left-eyebrow", new int[] {300, 293, 334, 296, 336, 285, 295, 282, 283, 276}, FaceRegion.EYEBROWS, 1),
            new Part("right-eyebrow", new int[] {70, 63, 105, 66, 107, 55, 65, 52, 53, 46}, FaceRegion.EYEBROWS, -1),
            new Part("nose", new int[] {1, 4, 5, 195, 197, 6, 168, 98, 327, 129, 358, 2, 94, 48, 278, 64, 294, 102, 331, 219, 439},
                    FaceRegion.NOSE, 0),
            new Part("mouth", new int[] {61, 291, 0, 17, 37, 267, 84, 314, 40, 270, 91, 321, 13, 14, 78, 308, 39, 269, 181, 405,
                    185, 409, 146, 375}, FaceRegion.MOUTH, 0),
            new Part("forehead", new int[] {151, 9, 8, 108, 337, 69, 299, 104, 333, 107, 336, 66, 296},
                    FaceRegion.FOREHEAD, 0),
            new Part("left-cheek", new int[] {280, 330, 266, 425, 411, 352, 345, 346, 347, 348, 329, 376, 433, 416},
                    FaceRegion.CHEEKS, 1),
            new Part("right-cheek", new int[] {50, 101, 36, 205, 187, 123, 116, 117, 118, 119, 100, 147, 213, 192},
                    FaceRegion.CHEEKS, -1),
            new Part("chin", new int[] {152, 148, 176, 149, 150, 377, 400, 378, 379, 175, 199, 200, 18, 83, 313, 201, 421, 208,
                    428, 171, 396}, FaceRegion.CHIN, 0));

    /** The face oval of the MediaPipe mesh, in order around: every source region is clipped to it. */
    static final int[] FACE_OVAL = {10, 338, 297, 332, 284, 251, 389, 356, 454, 323, 361, 288, 397, 365, 379, 378, 400, 377, 152, 148,
        176, 149, 150, 136, 172, 58, 132, 93, 234, 127, 162, 21, 54, 103, 67, 109};

    @Override
    public String describe() {
        return "elliptical components from the landmarks (stand-in), photo-luminance and front-shading portraits";
    }

    /**
     * The component masks in A (photo) and B (face front view), in {@link #PARTS} order. The target regions partition
     * the face seen in B (the pixels on face-region triangles): each such pixel goes to the component whose ellipse
     * is nearest in ellipse radius; each region is then widened by {@value #TARGET_MARGIN} px for the blending.
     */
    static List<ComponentPainter.Component> components(PaintExample ex, LuminancePortrait photo, PaintFace face, FrontShading front) {
        int s = front.size;
        Mesh m = face.mesh();
        boolean[] oval = new boolean[s * s];
        double[] uv = new double[2 * FACE_OVAL.length];
        int[] loop = new int[FACE_OVAL.length];
        for (int i = 0; i < FACE_OVAL.length; i++) {
            double[] q = photo.point(ex.landmarks(), FACE_OVAL[i]);
            uv[2 * i] = q[0] / s;
            uv[2 * i + 1] = 1 - q[1] / s;
            loop[i] = i;
        }
        UvRaster.polygon(uv, loop, s, s, oval);
        List<GrayU8> sources = new ArrayList<>();
        List<Ellipse> targets = new ArrayList<>();
        for (Part part : PARTS) {
            double[] src = new double[2 * part.mediapipe().length];
            for (int i = 0; i < part.mediapipe().length; i++) {
                double[] q = photo.point(ex.landmarks(), part.mediapipe()[i]);
                src[2 * i] = q[0];
                src[2 * i + 1] = q[1];
            }
            List<double[]> pts = new ArrayList<>();
            for (int v : face.reference().region(part.region())) {
                if (part.side() != 0 && Math.signum(m.x(v)) != part.side()) continue;
                pts.add(front.point(m, v));
            }
            double[] dst = new double[2 * pts.size()];
            for (int i = 0; i < pts.size(); i++) {
                dst[2 * i] = pts.get(i)[0];
                dst[2 * i + 1] = pts.get(i)[1];
            }
            GrayU8 source = Ellipse.fit(src, SOURCE_K, SOURCE_MARGIN).mask(s, s);
            for (int i = 0; i < oval.length; i++) if (!oval[i]) source.data[i] = 0;
            sources.add(source);
            targets.add(Ellipse.fit(dst, TARGET_K, 0));
        }
        int[] owner = new int[s * s];
        for (int y = 0; y < s; y++) {
            for (int x = 0; x < s; x++) {
                int q = y * s + x;
                owner[q] = -1;
                if (!front.onFace[q]) continue;
                double best = Double.MAX_VALUE;
                for (int k = 0; k < targets.size(); k++) {
                    double r = targets.get(k).radius(x + 0.5, y + 0.5);
                    if (r < best) {
                        best = r;
                        owner[q] = k;
                    }
                }
            }
        }
        List<ComponentPainter.Component> out = new ArrayList<>();
        for (int k = 0; k < PARTS.size(); k++) {
            GrayU8 t = new GrayU8(s, s);
            for (int y = 0; y < s; y++) {
                for (int x = 0; x < s; x++) {
                    int q = y * s + x;
                    if (Float.isNaN(front.depth[q]) || !near(owner, s, x, y, k)) continue;
                    t.data[q] = 1;
                }
            }
            out.add(new ComponentPainter.Component(PARTS.get(k).name(), sources.get(k), t));
        }
        return out;
    }

    /** Whether a pixel within {@value #TARGET_MARGIN} px (square) of (x, y) belongs to component k. */
    private static boolean near(int[] owner, int s, int x, int y, int k) {
        for (int dy = -TARGET_MARGIN; dy <= TARGET_MARGIN; dy++) {
            int yy = y + dy;
            if (yy < 0 || yy >= s) continue;
            for (int dx = -TARGET_MARGIN; dx <= TARGET_MARGIN; dx++) {
                int xx = x + dx;
                if (xx >= 0 && xx < s && owner[yy * s + xx] == k) return true;
            }
        }
        return false;
    }

    @Override
    public PaintedFace paint(PaintExample example, PaintFace face, PaintSettings settings, AnalogyMonitor monitor) {
        int s = settings.portraitSize();
        LuminancePortrait photo = new LuminancePortrait(example.photo(), example.landmarks(), s);
        between(monitor);
        FrontShading front = new FrontShading(face, s);
        between(monitor);
        List<ComponentPainter.Component> comps = components(example, photo, face, front);
        between(monitor);
        ComponentClock clock = new ComponentClock(monitor, comps.size());
        ComponentPainter.Painting painting = ComponentPainter.paint(photo.a, photo.aPrime, front.b, comps, settings.analogy(), clock);
        double[] ms = clock.millis();
        List<PaintedFace.Component> parts = new ArrayList<>();
        GrayU8 painted = new GrayU8(s, s);
        for (int k = 0; k < comps.size(); k++) {
            ComponentPainter.Component c = comps.get(k);
            AnalogyResult r = painting.components().get(k);
            parts.add(new PaintedFace.Component(c.name(), c.sourceMask(), c.targetMask(), r, ms[k]));
            for (int i = 0; i < painted.data.length; i++) if (r.target().data[i] != 0) painted.data[i] = 1;
        }
        long t0 = System.nanoTime();
        int[] base = skinMean(painting.image(), parts);
        InterleavedU8 tex = TextureBake.bake(face.mesh(), front, painting.image(), painted, base, settings.textureSize());
        double bake = (System.nanoTime() - t0) / 1e6;
        return new PaintedFace(tex, face.mesh(), photo.a, photo.aPrime, front.b, painting.image(), parts, bake);
    }

    /** A report between the stages before the analogies (nothing synthesised yet), and the cancellation asked. */
    private static void between(AnalogyMonitor m) {
        m.progress(0, 1);
        if (m.cancelled()) throw new AnalogyCancelledException();
    }

    /** Mean RGB of B′ over the skin components' target masks (all painted pixels when those are empty). */
    static int[] skinMean(InterleavedU8 bPrime, List<PaintedFace.Component> parts) {
        double[] sum = new double[3];
        long n = 0;
        for (PaintedFace.Component c : parts) {
            if (!SKIN.contains(c.name())) continue;
            byte[] t = c.analogy().target().data;
            for (int i = 0; i < t.length; i++) {
                if (t[i] == 0) continue;
                for (int b = 0; b < 3; b++) sum[b] += bPrime.data[4 * i + b] & 0xFF;
                n++;
            }
        }
        if (n == 0) return new int[] {200, 170, 150};
        return new int[] {(int) Math.round(sum[0] / n), (int) Math.round(sum[1] / n), (int) Math.round(sum[2] / n)};
    }
}
