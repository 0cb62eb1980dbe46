package org.facefit.paint;

import boofcv.alg.color.ColorYuv;
import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import boofcv.struct.image.Planar;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.ddogleg.nn.FactoryNearestNeighbor;
import org.ddogleg.nn.NearestNeighbor;
import org.ddogleg.nn.NnData;
import org.ddogleg.struct.DogArray;

/**
 * Image analogies, A : A′ :: B : B′ (Hertzmann, Jacobs, Oliver, Curless, Salesin, SIGGRAPH 2001, §3), as used for
 * the facial texture analogies of the crafting paper (§4). B′ is synthesised coarse to fine over Gaussian pyramids
 * in scan order; each pixel q takes the A′ value of the source pixel p whose {@link Features feature vector} best
 * matches q's: the better of an approximate nearest neighbour (DDogleg's seeded randomised kd-forest over
 * {@link FeatureProjection PCA-reduced} features, judged on the full ones) and the
 * coherence candidates s(r) + (q − r) of the already synthesised neighbours r, the latter preferred while
 * d_coh ≤ d_app (1 + 2^(l−L) κ) (§3.2, d the squared feature distance). Luminance is remapped
 * from A to B by mean and standard deviation (§3.4). Optional masks restrict the source pixels p (in A) and the
 * synthesised pixels q (in B). Single-threaded and deterministic for a given {@link AnalogyParams#seed()}.
 */
public final class ImageAnalogy {
    /** Smallest accepted image side, and the smallest side a pyramid level is allowed to have. */
    public static final int MIN_LEVEL_SIZE = 8;
    /** Largest accepted image, in pixels (the A features are held in memory: ~220 MB at this size). */
    public static final long MAX_PIXELS = 1L << 20;
    /** The monitor is called after this many synthesised pixels (a few tens of milliseconds). */
    public static final int REPORT_EVERY_PIXELS = 512;
    private static final int SPLIT_CANDIDATES = 5;
    /** Dimensions the features are reduced to for the nearest-neighbour search. */
    public static final int PCA_DIMS = 16;

    private ImageAnalogy() {
    }

    /**
     * Synthesises B′.
     *
     * @param sourceMask 1 where A pixels may be copied, null for all; the size of A
     * @param targetMask 1 where B′ is synthesised, null for all; the size of B
     * @throws AnalogyInputException one line naming the image and the problem
     */
    public static AnalogyResult synthesize(InterleavedU8 a, InterleavedU8 aFiltered, InterleavedU8 b, GrayU8 sourceMask,
                                           GrayU8 targetMask, AnalogyParams params, AnalogyMonitor monitor) {
        return synthesize(a, aFiltered, b, sourceMask, targetMask, null, params, monitor);
    }

    /**
     * Synthesises B′ with a position guide ({@link AnalogyGuide}, null for none) in the feature vectors.
     *
     * @throws AnalogyInputException one line naming the image and the problem
     */
    public static AnalogyResult synthesize(InterleavedU8 a, InterleavedU8 aFiltered, InterleavedU8 b, GrayU8 sourceMask,
                                           GrayU8 targetMask, AnalogyGuide guide, AnalogyParams params,
                                           AnalogyMonitor monitor) {
        check("example A", a);
        check("example A′", aFiltered);
        check("target B", b);
        if (a.width != aFiltered.width || a.height != aFiltered.height) {
            throw new AnalogyInputException("example A′ is " + aFiltered.width + "×" + aFiltered.height
                    + " but A is " + a.width + "×" + a.height + ": they must be the same size");
        }
        GrayU8 src = sourceMask != null ? sourceMask : full(a.width, a.height);
        GrayU8 tgt = targetMask != null ? targetMask : full(b.width, b.height);
        checkMask("source mask", src, a);
        checkMask("target mask", tgt, b);
        if (guide != null && (guide.ax().width != a.width || guide.ax().height != a.height
                || guide.bx().width != b.width || guide.bx().height != b.height)) {
            throw new AnalogyInputException("the guide's planes are not the size of A and B");
        }
        int levels = Pyramid.levelsFor(params.levels(), MIN_LEVEL_SIZE, a.width, a.height, b.width, b.height);
        return new Run(a, aFiltered, b, src, tgt, guide, params, levels, monitor).run();
    }

    private static void check(String name, InterleavedU8 img) {
        if (img.numBands < 3) throw new AnalogyInputException(name + " has " + img.numBands + " bands, need RGB");
        if (img.width < MIN_LEVEL_SIZE || img.height < MIN_LEVEL_SIZE) {
            throw new AnalogyInputException(name + " is " + img.width + "×" + img.height + ", smaller than "
                    + MIN_LEVEL_SIZE + "×" + MIN_LEVEL_SIZE);
        }
        if ((long) img.width * img.height > MAX_PIXELS) {
            throw new AnalogyInputException(name + " is " + img.width + "×" + img.height + ", more than "
                    + MAX_PIXELS + " pixels");
        }
    }

    private static void checkMask(String name, GrayU8 mask, InterleavedU8 img) {
        if (mask.width != img.width || mask.height != img.height) {
            throw new AnalogyInputException(name + " is " + mask.width + "×" + mask.height + " but its image is "
                    + img.width + "×" + img.height);
        }
        for (int y = 0; y < mask.height; y++) {
            for (int x = 0; x < mask.width; x++) if (mask.get(x, y) != 0) return;
        }
        throw new AnalogyInputException(name + " is empty");
    }

    static GrayU8 full(int w, int h) {
        GrayU8 m = new GrayU8(w, h);
        m.data = new byte[w * h];
        java.util.Arrays.fill(m.data, (byte) 1);
        return m;
    }

    /** One synthesis: the pyramids and the per-level state. */
    private static final class Run {
        private final AnalogyParams p;
        private final int levels;
        private final AnalogyMonitor monitor;
        private final GrayF32[] ya;
        private final GrayF32[] yap;
        private final GrayF32[] yb;
        private final GrayF32[] ybp;
        private final GrayU8[] srcMask;
        private final GrayU8[] tgtMask;
        private final Planar<GrayF32> rgbAp;
        private final Planar<GrayF32> rgbB;
        private final int[][] source;
        private final GrayF32[][] guideA;
        private final GrayF32[][] guideB;
        private final float guideWeight;
        private final double guideSlack;
        private final long total;
        private long done;
        private long coherent;
        private long finest;

        Run(InterleavedU8 a, InterleavedU8 ap, InterleavedU8 b, GrayU8 src, GrayU8 tgt, AnalogyGuide guide, AnalogyParams p,
            int levels, AnalogyMonitor monitor) {
            this.p = p;
            this.levels = levels;
            this.monitor = monitor;
            rgbAp = ColourPlanes.rgb(ap);
            rgbB = ColourPlanes.rgb(b);
            GrayF32 la = ColourPlanes.luminance(ColourPlanes.rgb(a));
            GrayF32 lap = ColourPlanes.luminance(rgbAp);
            GrayF32 lb = ColourPlanes.luminance(rgbB);
            if (p.remapLuminance()) LuminanceRemap.remap(la, src, lb, tgt, la, lap);
            ya = Pyramid.gaussian(la, levels);
            yap = Pyramid.gaussian(lap, levels);
            yb = Pyramid.gaussian(lb, levels);
            srcMask = Pyramid.mask(src, levels);
            tgtMask = Pyramid.mask(tgt, levels);
            if (guide != null) {
                guideA = new GrayF32[][] {Pyramid.gaussian(guide.ax(), levels), Pyramid.gaussian(guide.ay(), levels)};
                guideB = new GrayF32[][] {Pyramid.gaussian(guide.bx(), levels), Pyramid.gaussian(guide.by(), levels)};
                guideWeight = (float) guide.weight();
                guideSlack = guide.slack();
            } else {
                guideA = null;
                guideB = null;
                guideWeight = 0;
                guideSlack = 0;
            }
            ybp = new GrayF32[levels];
            source = new int[levels][];
            long t = 0;
            for (int l = 0; l < levels; l++) {
                ybp[l] = yb[l].clone();
                t += count(tgtMask[l]);
            }
            total = t;
        }

        AnalogyResult run() {
            for (int l = levels - 1; l >= 0; l--) level(l);
            InterleavedU8 out = new InterleavedU8(rgbB.width, rgbB.height, 4);
            float[] yuv = new float[3];
            float[] rgb = new float[3];
            for (int i = 0; i < source[0].length; i++) {
                int s = source[0][i];
                if (s < 0) continue;
                int o = out.startIndex + (i / out.width) * out.stride + (i % out.width) * 4;
                if (p.colour() == AnalogyParams.ColourMode.COPY_EXAMPLE) {
                    for (int c = 0; c < 3; c++) rgb[c] = rgbAp.getBand(c).data[s];
                } else {
                    ColorYuv.rgbToYuv(rgbB.getBand(0).data[i], rgbB.getBand(1).data[i], rgbB.getBand(2).data[i], yuv);
                    ColorYuv.yuvToRgb(ybp[0].data[i], yuv[1], yuv[2], rgb);
                }
                for (int c = 0; c < 3; c++) out.data[o + c] = (byte) ColourPlanes.clamp(rgb[c]);
                out.data[o + 3] = (byte) 0xFF;
            }
            return new AnalogyResult(out, source[0], tgtMask[0], finest == 0 ? 0 : coherent / (double) finest);
        }

        private void level(int l) {
            boolean coarse = l < levels - 1;
            Features f = new Features(p.fineSize(), p.coarseSize(), coarse);
            GrayF32 a = ya[l];
            GrayF32 ap = yap[l];
            GrayF32 ac = coarse ? ya[l + 1] : null;
            GrayF32 apc = coarse ? yap[l + 1] : null;
            GrayU8 sm = srcMask[l];
            int length = f.length() + (guideA != null ? 2 : 0);
            int[] candidate = new int[a.width * a.height];
            List<float[]> points = new ArrayList<>();
            for (int y = 0; y < a.height; y++) {
                for (int x = 0; x < a.width; x++) {
                    int i = y * a.width + x;
                    candidate[i] = -1;
                    if (sm.data[i] == 0) continue;
                    float[] v = new float[length];
                    f.extract(a, ap, ac, apc, x, y, v);
                    if (guideA != null) guided(guideA, l, i, v);
                    candidate[i] = points.size();
                    points.add(v);
                }
            }
            report();
            FeatureProjection pca = FeatureProjection.fit(points, PCA_DIMS);
            report();
            List<float[]> reduced = new ArrayList<>(points.size());
            for (float[] v : points) {
                float[] r = new float[pca.dims()];
                pca.project(v, r);
                reduced.add(r);
            }
            NearestNeighbor<float[]> nn = FactoryNearestNeighbor.kdRandomForest(new FeatureDistance(pca.dims()),
                    p.searchNodes(), p.trees(), Math.min(SPLIT_CANDIDATES, pca.dims()), p.seed() * 31 + l);
            report();
            nn.setPoints(reduced, true);
            report();
            NearestNeighbor.Search<float[]> search = nn.createSearch();
            DogArray<NnData<float[]>> hits = new DogArray<>(NnData::new);
            int[] pixelOf = new int[points.size()];
            for (int i = 0; i < candidate.length; i++) if (candidate[i] >= 0) pixelOf[candidate[i]] = i;

            GrayF32 b = yb[l];
            GrayF32 bp = ybp[l];
            GrayF32 bc = coarse ? yb[l + 1] : null;
            GrayF32 bpc = coarse ? ybp[l + 1] : null;
            GrayU8 tm = tgtMask[l];
            int[] s = new int[b.width * b.height];
            java.util.Arrays.fill(s, -1);
            source[l] = s;
            int[] used = new int[a.width * a.height];
            double fair = Math.max(1, count(tm) / (double) points.size());
            double reuse = p.reuse();
            float[] slack = guideB == null ? null : AnalogyGuide.slackOf(guideB[0][l], guideB[1][l], l, guideSlack);
            SplittableRandom jitter = new SplittableRandom(p.seed() * 131 + l);
            int k = Math.min(p.candidates(), points.size());
            float[] q = new float[length];
            float[] qr = new float[pca.dims()];
            double factor = 1 + Math.pow(2, -l) * p.kappa();
            for (int y = 0; y < b.height; y++) {
                for (int x = 0; x < b.width; x++) {
                    int qi = y * b.width + x;
                    if (tm.data[qi] == 0) continue;
                    f.extract(b, bp, bc, bpc, x, y, q);
                    float sq = 0;
                    if (guideB != null) {
                        guided(guideB, l, qi, q);
                        sq = slack[qi];
                        jittered(q, sq, jitter);
                    }
                    pca.project(q, qr);
                    if (guideB != null) guided(guideB, l, qi, q);
                    search.findNearest(qr, -1, k, hits);
                    int best = -1;
                    double dApp = Double.POSITIVE_INFINITY;
                    for (int h = 0; h < hits.size; h++) {
                        int ci = hits.get(h).index;
                        double d = distance(q, points.get(ci), sq) * penalty(used[pixelOf[ci]], fair, reuse);
                        if (d < dApp) {
                            dApp = d;
                            best = pixelOf[ci];
                        }
                    }
                    int bestCoh = -1;
                    double dCoh = Double.POSITIVE_INFINITY;
                    for (int c = 0; c < f.causalCount(); c++) {
                        int rx = x + f.causalDx(c);
                        int ry = y + f.causalDy(c);
                        if (rx < 0 || ry < 0 || rx >= b.width || ry >= b.height) continue;
                        int sr = s[ry * b.width + rx];
                        if (sr < 0) continue;
                        int cx = sr % a.width - f.causalDx(c);
                        int cy = sr / a.width - f.causalDy(c);
                        if (cx < 0 || cy < 0 || cx >= a.width || cy >= a.height) continue;
                        int ci = candidate[cy * a.width + cx];
                        if (ci < 0) continue;
                        double d = distance(q, points.get(ci), sq) * penalty(used[pixelOf[ci]], fair, reuse);
                        if (d < dCoh) {
                            dCoh = d;
                            bestCoh = pixelOf[ci];
                        }
                    }
                    boolean useCoh = bestCoh >= 0 && dCoh <= dApp * factor;
                    int chosen = useCoh ? bestCoh : best;
                    s[qi] = chosen;
                    used[chosen]++;
                    bp.data[qi] = ap.data[chosen];
                    if (l == 0) {
                        finest++;
                        if (useCoh) coherent++;
                    }
                    if (++done % REPORT_EVERY_PIXELS == 0) report();
                }
            }
            report();
        }

        /**
         * Squared feature distance with the guide's slack: the appearance entries as they are, the guide's two by
         * weight² (max(0, distance − slack))² ({@link AnalogyGuide}).
         */
        private double distance(float[] q, float[] v, float slack) {
            if (guideA == null) return FeatureDistance.squared(q, v);
            int n = q.length - 2;
            double app = FeatureDistance.squared(q, v, n);
            double gx = q[n] - v[n], gy = q[n + 1] - v[n + 1];
            double off = Math.sqrt(gx * gx + gy * gy) - guideWeight * slack;
            return off <= 0 ? app : app + off * off;
        }

        /** The reuse factor 1 + β max(0, n − n̄) / n̄ of a candidate already copied n times ({@link AnalogyParams#reuse()}). */
        private static double penalty(int n, double fair, double beta) {
            return n <= fair ? 1 : 1 + beta * (n - fair) / fair;
        }

        /** Moves the guide entries of a query to a uniform random point within {@code slack} of its place. */
        private void jittered(float[] q, float slack, SplittableRandom rnd) {
            if (slack <= 0) return;
            double r = slack * Math.sqrt(rnd.nextDouble()), t = 2 * Math.PI * rnd.nextDouble();
            q[q.length - 2] += (float) (guideWeight * r * Math.cos(t));
            q[q.length - 1] += (float) (guideWeight * r * Math.sin(t));
        }

        /** The guide's two entries at the end of a feature vector. */
        private void guided(GrayF32[][] g, int l, int i, float[] v) {
            v[v.length - 2] = guideWeight * g[0][l].data[i];
            v[v.length - 1] = guideWeight * g[1][l].data[i];
        }

        private void report() {
            monitor.progress(done, total);
            if (monitor.cancelled()) throw new AnalogyCancelledException();
        }

        private static long count(GrayU8 m) {
            long n = 0;
            for (byte v : m.data) if (v != 0) n++;
            return n;
        }
    }
}
