package org.facefit.paint;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.facefit.facespace.ReferenceModel;
import org.facefit.landmarks.FaceLandmarks;
import org.facefit.landmarks.LandmarkResult;
import org.facefit.landmarks.PhotoLandmarker;
import org.facefit.mesh.Mesh;

/**
 * Paints a face's texture from an example photo by facial texture analogies (crafting paper §4, Fig. 3): the photo
 * portrait A ({@link PhotoPortrait}) : the photo A′ :: the face's portrait B in its texture layout
 * ({@link TexturePortrait}) : the texture B′, one {@link ImageAnalogy} per {@link FaceComponent}, each copying only
 * from its own component of the photo ({@link PhotoComponents}) into its own component of the texture
 * ({@link TextureComponents}, widened by the overlap margin), guided by position ({@link AnalogyGuide}: each texel
 * prefers the photo pixels near where the {@link FaceWarp} of the portraits' contour curves puts it, so eyes, brows,
 * lips and hair come from their own places in the photo), joined by multi-band blending weighted by the
 * components' own (disjoint) texels; the rest of the texture is filled smoothly from the face's border
 * ({@code texture.MembraneFill}). The photo is first cropped to the face and scaled to the texture's eye distance
 * ({@link PhotoCrop}); each analogy runs on the bounding boxes of its masks, and components run in parallel on
 * {@link PaintOptions#threads()} threads. The result depends only on the inputs and the seed, not on the threads.
 * <p>
 * Progress: the monitor's {@code progress(done, total)} counts synthesised texels of all components (pyramid levels
 * included), reported every {@link ImageAnalogy#REPORT_EVERY_PIXELS} texels of any component and between the
 * stages, and at least every {@value Progress#HEARTBEAT_MS} ms by a heartbeat; calls come from worker threads,
 * one at a time. {@code cancelled()} is asked at the same moments; a
 * cancellation ends the call with {@link AnalogyCancelledException}.
 */
public final class FacePainter {
    /** Smallest photo side accepted. */
    public static final int MIN_PHOTO = 32;
    /** Largest photo accepted, in pixels. */
    public static final long MAX_PHOTO_PIXELS = 1L << 26;
    /** Smallest outer-eye distance in the photo, in pixels, that still shows a face's texture. */
    public static final double MIN_EYE_PIXELS = 16;
    private static final int MEMBRANE_SWEEPS = 80;
    /**
     * Weight of the position guide ({@link AnalogyGuide}): feature units per photo pixel. A match one pixel from the
     * texel's analogous place costs 24² = 576, as much as a luminance difference of about 4.4 grey levels over the
     * whole neighbourhood (the feature weights' squares sum to about 30): the layout follows the curves and the
     * luminance features choose among the pixels a few pixels around. Weaker guides (8, and 8 growing ×2 per
     * coarser level) let the mouth and eyes fall apart into pieces of other places.
     */
    static final double GUIDE_WEIGHT = 24;
    /**
     * The guide's slack where the texture stretches the photo ({@link AnalogyGuide}), in outer-eye distances: 0.08,
     * about 10 photo pixels at 512², so the scalp and the jaw copy runs of skin and hair from around their
     * analogous places instead of one patch over and over.
     */
    static final double GUIDE_SLACK = 0.08;
    /**
     * The photo's components are widened by a third of the texture's margin: enough to give the analogy sources
     * near a border, little enough that the nose does not reach the teeth nor a cheek the eye.
     */
    static final int PHOTO_MARGIN_DIVISOR = 3;

    private static ReferenceModel reference;
    private static int[] vertexLabels;
    private static PaintLayout layout;

    private FacePainter() {
    }

    /**
     * Paints with the photo's landmarks found by the detector.
     *
     * @throws PaintInputException "photo: no face found" and the other bad-input lines of
     *                             {@link #paint(InterleavedU8, double[], Mesh, PaintOptions, AnalogyMonitor)}
     */
    public static FacePainting paint(InterleavedU8 photo, PhotoLandmarker detector, Mesh face, PaintOptions options,
                                     AnalogyMonitor monitor) {
        checkPhoto(photo);
        LandmarkResult r = detector.landmarks(photo);
        FaceLandmarks lm = r.face().orElseThrow(() -> new PaintInputException("photo: " + LandmarkResult.NO_FACE));
        return paint(photo, lm.xyz(), face, options, monitor);
    }

    /**
     * Paints the face's texture from the photo.
     *
     * @param photo     the example photo, RGBA
     * @param landmarks its 478 MediaPipe landmarks, x, y, z interleaved, in its pixels
     * @param face      a face mesh in the reference topology (the embedded head's vertices and triangles, any
     *                  positions: the standard face or a crafted one); its own UVs are not used
     * @throws PaintInputException   one line naming the input and the problem
     * @throws AnalogyCancelledException when the monitor cancels
     */
    public static FacePainting paint(InterleavedU8 photo, double[] landmarks, Mesh face, PaintOptions options,
                                     AnalogyMonitor monitor) {
        long start = System.nanoTime();
        checkPhoto(photo);
        checkLandmarks(landmarks, photo);
        ReferenceModel ref = reference();
        checkFace(face, ref.mesh());
        PaintLayout pl = layout();
        double eye = pl.eyeDistance() * options.textureSize();
        int margin = (int) Math.round(options.margin() * eye);
        try (Progress progress = new Progress(monitor)) {
            return paint(photo, landmarks, face, options, ref, pl, eye, margin, progress, start);
        }
    }

    private static FacePainting paint(InterleavedU8 photo, double[] landmarks, Mesh face, PaintOptions options,
                                      ReferenceModel ref, PaintLayout pl, double eye, int margin, Progress progress,
                                      long start) {
        int size = options.textureSize();
        progress.stage();
        TextureLayout tl = TextureLayout.of(pl.unclamped(face), size, size);
        ComponentMasks refMasks = TextureComponents.of(tl, vertexLabels, margin);
        progress.stage();
        PhotoCrop crop = PhotoCrop.of(photo, landmarks, eye);
        if ((long) crop.image().width * crop.image().height > ImageAnalogy.MAX_PIXELS) {
            throw new PaintInputException("photo: the face scaled to the texture is " + crop.image().width + "×"
                    + crop.image().height + ", more than " + ImageAnalogy.MAX_PIXELS + " pixels; use a smaller texture");
        }
        boolean[] person = crop.crop(person(photo, landmarks), photo.width, photo.height);
        ComponentMasks photoMasks = PhotoComponents.of(crop.xy(), crop.image().width, crop.image().height,
                margin / PHOTO_MARGIN_DIVISOR, crop.image(), person);
        InterleavedU8 a = PhotoPortrait.of(crop.image(), crop.xy());
        InterleavedU8 b = TexturePortrait.of(tl, face, ref, eye);
        float[] warp = FaceWarp.of(tl, ref, crop.xy());
        ComponentMasks texMasks = TextureComponents.refined(refMasks, tl, warp, photoMasks);
        AnalogyGuide guide = guide(warp, crop, size, eye);
        progress.stage();
        for (FaceComponent c : FaceComponent.values()) {
            if (photoMasks.count(c) == 0) {
                throw new PaintInputException("photo: the landmarks leave no pixel for the " + c.fileName()
                        + " (is the face cut off by the photo's edge?)");
            }
        }
        List<ComponentPainting> parts = run(a, crop.image(), b, photoMasks, texMasks, guide, options, progress);
        progress.stage();
        List<AnalogyResult> results = new ArrayList<>();
        List<GrayU8> own = new ArrayList<>();
        for (ComponentPainting p : parts) {
            results.add(p.result());
            own.add(texMasks.own(p.component()));
        }
        InterleavedU8 texture = ComponentPainter.blend(results, own, blendLevels(margin));
        progress.stage();
        fillRest(texture, results);
        progress.stage();
        return new FacePainting(texture, pl.apply(face), texMasks, crop.image(), photoMasks, a, b, parts,
                (System.nanoTime() - start) / 1_000_000);
    }

    private static List<ComponentPainting> run(InterleavedU8 a, InterleavedU8 ap, InterleavedU8 b, ComponentMasks src,
                                               ComponentMasks tgt, AnalogyGuide guide, PaintOptions options,
                                               Progress progress) {
        FaceComponent[] order = FaceComponent.values().clone();
        Map<FaceComponent, Integer> counts = tgt.counts();
        Arrays.sort(order, (x, y) -> Integer.compare(counts.get(y), counts.get(x)));
        for (FaceComponent c : order) progress.expect(c, MaskOps.count(tgt.widened(c)));
        EnumMap<FaceComponent, ComponentPainting> done = new EnumMap<>(FaceComponent.class);
        ExecutorService pool = Executors.newFixedThreadPool(options.threads(), r -> {
            Thread t = new Thread(r, "facefit-paint");
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<ComponentPainting>> futures = new ArrayList<>();
            for (FaceComponent c : order) {
                if (MaskOps.count(tgt.widened(c)) == 0) continue;
                futures.add(pool.submit(() -> ComponentJob.paint(c, a, ap, b, src.widened(c), tgt.widened(c),
                        guide, options.params(), progress.part(c))));
            }
            for (Future<ComponentPainting> f : futures) {
                ComponentPainting p = get(f, futures);
                done.put(p.component(), p);
            }
        } finally {
            pool.shutdownNow();
        }
        if (done.isEmpty()) throw new PaintInputException("face: no texel of the texture lies in a face component");
        return new ArrayList<>(done.values());
    }

    private static ComponentPainting get(Future<ComponentPainting> f, List<Future<ComponentPainting>> all) {
        try {
            return f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            for (Future<ComponentPainting> g : all) g.cancel(true);
            throw new AnalogyCancelledException();
        } catch (ExecutionException e) {
            for (Future<ComponentPainting> g : all) g.cancel(true);
            if (e.getCause() instanceof RuntimeException re) throw re;
            throw new IllegalStateException(e.getCause());
        }
    }

    /** Per photo pixel whether it shows the person (face, hair, neck) rather than background ({@code HeadSegmentation}). */
    private static boolean[] person(InterleavedU8 photo, double[] xyz) {
        int[] ids = MediaPipeRegions.embedded().get("silhouette");
        double[] xs = new double[ids.length], ys = new double[ids.length];
        for (int k = 0; k < ids.length; k++) {
            xs[k] = xyz[3 * ids[k]];
            ys[k] = xyz[3 * ids[k] + 1];
        }
        boolean[] face = new boolean[photo.width * photo.height];
        org.facefit.texture.UvRaster.polygon(xs, ys, photo.width, photo.height, face);
        boolean[] bg = org.facefit.texture.HeadSegmentation.segment(org.facefit.image.Rgba.toArgb(photo), photo.width,
                photo.height, face).background();
        for (int i = 0; i < bg.length; i++) bg[i] = !bg[i];
        return bg;
    }

    /** The position guide: photo pixels by their coordinates, texels by where {@link FaceWarp} puts them. */
    private static AnalogyGuide guide(float[] warp, PhotoCrop crop, int size, double eye) {
        GrayF32 bx = new GrayF32(size, size), by = new GrayF32(size, size);
        for (int i = 0; i < size * size; i++) {
            bx.data[i] = warp[2 * i];
            by.data[i] = warp[2 * i + 1];
        }
        GrayF32[] a = AnalogyGuide.coordinates(crop.image().width, crop.image().height);
        return new AnalogyGuide(a[0], a[1], bx, by, GUIDE_WEIGHT, GUIDE_SLACK * eye);
    }

    /** Texels no component synthesised take a membrane fill from those that were. */
    private static void fillRest(InterleavedU8 texture, List<AnalogyResult> results) {
        int w = texture.width, h = texture.height;
        boolean[] known = new boolean[w * h];
        for (AnalogyResult r : results) for (int i = 0; i < known.length; i++) if (r.target().data[i] != 0) known[i] = true;
        boolean[] hole = new boolean[w * h];
        for (int i = 0; i < hole.length; i++) hole[i] = !known[i];
        int[] argb = org.facefit.image.Rgba.toArgb(texture);
        org.facefit.texture.MembraneFill.fill(argb, w, h, known, hole, MEMBRANE_SWEEPS);
        org.facefit.image.Rgba.setArgb(texture, argb);
    }

    /**
     * Levels of the multi-band blend: the transition at the coarsest level is about 2^levels texels wide, which must
     * stay within the margin the layers were synthesised over.
     */
    static int blendLevels(int margin) {
        int l = 1;
        while ((2 << l) <= margin && l < ComponentPainter.BLEND_LEVELS) l++;
        return l;
    }

    private static void checkPhoto(InterleavedU8 photo) {
        if (photo == null) throw new PaintInputException("photo: none given");
        if (photo.numBands != 4) throw new PaintInputException("photo: " + photo.numBands + " bands, need RGBA");
        if (photo.width < MIN_PHOTO || photo.height < MIN_PHOTO) {
            throw new PaintInputException("photo: " + photo.width + "×" + photo.height + " is smaller than " + MIN_PHOTO
                    + "×" + MIN_PHOTO);
        }
        if ((long) photo.width * photo.height > MAX_PHOTO_PIXELS) {
            throw new PaintInputException("photo: " + photo.width + "×" + photo.height + " is more than " + MAX_PHOTO_PIXELS
                    + " pixels");
        }
    }

    private static void checkLandmarks(double[] xyz, InterleavedU8 photo) {
        if (xyz == null) throw new PaintInputException("photo: no landmarks (no face found?)");
        if (xyz.length != 3 * FaceLandmarks.POINTS) {
            throw new PaintInputException("photo: " + xyz.length / 3 + " landmarks, need " + FaceLandmarks.POINTS);
        }
        for (int i = 0; i < xyz.length; i++) {
            if (!Double.isFinite(xyz[i])) throw new PaintInputException("photo: landmark " + i / 3 + " is not finite");
        }
        double eye = Math.hypot(xyz[3 * 263] - xyz[3 * 33], xyz[3 * 263 + 1] - xyz[3 * 33 + 1]);
        if (eye < MIN_EYE_PIXELS) {
            throw new PaintInputException(String.format(java.util.Locale.ROOT,
                    "photo: the face is too small (eye corners %.1f px apart, need %.0f)", eye, MIN_EYE_PIXELS));
        }
        for (int i : new int[] {33, 263, 1, 152}) {
            double x = xyz[3 * i], y = xyz[3 * i + 1];
            if (x < 0 || y < 0 || x > photo.width || y > photo.height) {
                throw new PaintInputException("photo: landmark " + i + " (" + Math.round(x) + ", " + Math.round(y)
                        + ") lies outside the " + photo.width + "×" + photo.height + " photo: landmarks of another image?");
            }
        }
    }

    private static void checkFace(Mesh face, Mesh ref) {
        if (face == null) throw new PaintInputException("face: none given");
        if (face.vertexCount() != ref.vertexCount() || !Arrays.equals(face.triangles(), ref.triangles())) {
            throw new PaintInputException("face: " + face.vertexCount() + " vertices and " + face.triangleCount()
                    + " triangles, not the reference topology (" + ref.vertexCount() + " vertices, " + ref.triangleCount()
                    + " triangles in the embedded head's order)");
        }
        for (double v : face.positions()) {
            if (!Double.isFinite(v)) throw new PaintInputException("face: a vertex position is not finite");
        }
    }

    private static synchronized ReferenceModel reference() {
        if (reference == null) {
            reference = ReferenceModel.embedded();
            vertexLabels = TextureComponents.vertexLabels(reference);
        }
        return reference;
    }

    private static synchronized PaintLayout layout() {
        if (layout == null) layout = PaintLayout.of(reference(), vertexLabels);
        return layout;
    }
}
