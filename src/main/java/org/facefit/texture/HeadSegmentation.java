package org.facefit.texture;

import boofcv.abst.segmentation.ImageSuperpixels;
import boofcv.alg.color.ColorLab;
import boofcv.alg.filter.derivative.DerivativeType;
import boofcv.alg.filter.derivative.GImageDerivativeOps;
import boofcv.factory.segmentation.ConfigSlic;
import boofcv.factory.segmentation.FactoryImageSegmentation;
import boofcv.struct.border.BorderType;
import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayS32;
import boofcv.struct.image.ImageType;
import boofcv.struct.image.Planar;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * Person / background segmentation of a portrait around its face, seeded by the face itself: the photo
 * background that the rest of the head must not show (FaceFit paper §4.3 maps the photo around the
 * face onto the rest of the head).
 *
 * <ol>
 *   <li>Face ellipse: centroid and half-axes a = 2σx, b = 2σy of the face region's pixels (a uniform
 *       ellipse has σ = half-axis / 2). Every length below is in these units (ρ, the normalised radius
 *       √((x−cx)²/a² + (y−cy)²/b²)), so the rule does not depend on the photo's size or framing.</li>
 *   <li>Work image: the box ρ ≤ {@link #ROI_RHO} (clipped to the photo), box-averaged to at most
 *       {@link #WORK_SIDE} pixels on its longer side; BoofCV SLIC superpixels on it, CIE Lab means per
 *       superpixel ({@link ColorLab}). Photo pixels outside it are background: the head ends near ρ = 1.4.</li>
 *   <li>Seeds: person = superpixels mostly of face pixels (skin) and the cap just above the face
 *       ({@link #HAIR_RHO}, {@link #HAIR_TOP}, {@link #HAIR_SIDE}: hair or scalp in a portrait); background = superpixels
 *       whose centroid lies at ρ ≥ {@link #BACKGROUND_RHO} of the head ellipse ({@link #HEAD_WIDTH}) and
 *       above the chin (y &lt; cy + b: below it is the body, neither head nor wall).</li>
 *   <li>Data term per superpixel: background likelihood from its distance d (Lab, lightness weighted
 *       {@link #LIGHTNESS_WEIGHT}, and the fine-scale texture: τ = ln of the superpixel's mean Sobel gradient
 *       magnitude of the photo's luma, at the photo's own resolution, over the face superpixels' median, weighted
 *       {@link #TEXTURE_WEIGHT}: strands of hair against a smooth or out-of-focus wall of nearly their colour) to the nearest
 *       background seeds (mean of the {@link #NEAREST} nearest), exp(−d²/2σ²) with σ = {@link #COLOUR_SIGMA};
 *       floored at {@link #UNSEEN_BACKGROUND}; person likelihood the same against the person seeds, floored
 *       at {@link #UNSEEN_LIKELIHOOD}; spatial prior (ρ of the head ellipse)
 *       P(background) = logistic((ρ − {@link #PRIOR_RHO}) / {@link #PRIOR_WIDTH}).</li>
 *   <li>Smoothing: the labelling of least energy (data term plus a Potts term over superpixel adjacency weighted
 *       by colour similarity, λ·exp(−d²/2σ²) per differing pair, {@link #SMOOTHING}), found exactly by a minimum
 *       cut ({@link SuperpixelCut}; Boykov and Jolly 2001): a wall region inside the head ellipse that continues
 *       the wall outside it without an edge goes with the wall, where local updates left it person.</li>
 *   <li>Connectivity: person superpixels not connected to the face through person superpixels are
 *       background (a curtain fold that happens to be unlike the wall).</li>
 *   <li>Boundary: a photo pixel of a work pixel next to a superpixel of the other label takes the label of
 *       whichever of the two superpixels' mean colours is closer to its own (superpixels are a few photo
 *       pixels coarse: a fringe of curtain along the hair).</li>
 * </ol>
 */
public final class HeadSegmentation {
    /**
     * The head ellipse from the face ellipse, after average adult anthropometry: the head is about 1.1× as wide
     * as the face region (head breadth against bizygomatic breadth) and reaches from the chin to about 2.7 face
     * half-heights above it (head height ≈ 1.35× the forehead-to-chin face height): half-axes 1.1·a and
     * 1.35·b, centre 0.35·b above the face's.
     */
    public static final double HEAD_WIDTH = 1.1;
    /** See {@link #HEAD_WIDTH}. */
    public static final double HEAD_HEIGHT = 1.35;
    /** See {@link #HEAD_WIDTH}. */
    public static final double HEAD_SHIFT = 0.35;
    /**
     * Below the face's centre the person goes on as the neck: a column about 0.8× as wide as the face region
     * (neck breadth against bizygomatic breadth); there ρ is the smaller of the head ellipse's and |x − cx| / (0.8·a).
     */
    public static final double NECK_WIDTH = 0.8;
    /** Half-extent of the work region in face radii. */
    public static final double ROI_RHO = 3.2;
    /** Longer side of the work image (pixels). */
    public static final int WORK_SIDE = 240;
    /**
     * SLIC superpixels on the work image (about 7×7 work pixels, 0.2 face radii, each): fine enough that a band of
     * short or receding hair (about 0.3 face radii at the top of the head) has superpixels of its own instead of
     * sharing them with the wall or the forehead.
     */
    public static final int REGIONS = 1000;
    /** A superpixel covers at least this many work pixels: a small photo gets fewer than {@link #REGIONS}. */
    public static final int MIN_REGION_PIXELS = 16;
    /** SLIC's spatial weight (BoofCV's default). */
    public static final float SPATIAL_WEIGHT = 200f;
    /** Background seeds lie at least this many face radii from the face centre (the head ends near 1.4). */
    public static final double BACKGROUND_RHO = 1.8;
    /** Nearest seeds averaged for a colour distance. */
    public static final int NEAREST = 3;
    /**
     * Colour scale of the likelihoods (Lab units; a just noticeable difference is about 2.3): about 2.4 JND. The
     * superpixel means average the pixel noise away, so two surfaces a few JND apart (grey hair and a cream wall)
     * still differ by several σ; a wider scale let the head ellipse's prior keep the wall above short hair.
     */
    public static final double COLOUR_SIGMA = 5.5;
    /**
     * Weight of Lab's lightness in colour distances: shading changes a fold of cloth or a strand of hair
     * mostly in lightness, so lightness counts half as much as chroma.
     */
    public static final double LIGHTNESS_WEIGHT = 0.5;
    /**
     * Weight of the fine-scale texture in the distances (Lab units per unit of the log texture ratio τ, see the class
     * comment): hair has strands where a wall (or an out-of-focus background) is smooth, so a light wall and light hair
     * of nearly one colour still differ. A ratio of 2 (τ differs by ln 2) weighs as much as {@link #COLOUR_SIGMA}.
     */
    public static final double TEXTURE_WEIGHT = COLOUR_SIGMA / Math.log(2);
    /**
     * Added to the gradient magnitudes before their ratio (BoofCV Sobel units): about an 8-bit photo's quantisation,
     * so two flat regions do not differ by a large log ratio of their noise.
     */
    public static final double TEXTURE_FLOOR = 4.0;
    /** Person likelihood of a colour no person seed has. */
    public static final double UNSEEN_LIKELIHOOD = 0.01;
    /**
     * Background likelihood of a colour no background seed has: higher than {@link #UNSEEN_LIKELIHOOD}, since a
     * photo's background varies more than a person's skin and hair.
     */
    public static final double UNSEEN_BACKGROUND = 0.05;
    /**
     * The top of the head (hair, or the scalp) seeds the person model: superpixels within this radius of the
     * face ellipse ... (the head ellipse's top lies {@link #HEAD_SHIFT} + {@link #HEAD_HEIGHT} = 1.7 face radii above
     * the face's centre, so up to 1.5 the cap is the skull's, hair or scalp, on an average head; the face region ends
     * mid-forehead, and a receding hairline puts the hair between about 1.4 and 1.7)
     */
    public static final double HAIR_RHO = 1.5;
    /** ... whose centroid lies above cy − HAIR_TOP·b ... */
    public static final double HAIR_TOP = 0.6;
    /**
     * ... and within this many face half-widths of the face's vertical axis: the skull above the forehead is
     * about as wide as the face region, beside it (the cap's corners) a portrait shows the wall.
     */
    public static final double HAIR_SIDE = 0.8;
    /** Normalised radius where the spatial prior is even. */
    public static final double PRIOR_RHO = 1.3;
    /** Width of the spatial prior's transition (face radii). */
    public static final double PRIOR_WIDTH = 0.2;
    /**
     * Potts weight per pair of similar neighbours (in log-probability units): as strong as the data term of a
     * superpixel whose colour is about one σ nearer one model than the other, so a region connected to the wall
     * through wall-coloured neighbours follows the wall unless its own evidence is clear.
     */
    public static final double SMOOTHING = 1.0;

    /**
     * The segmentation.
     *
     * @param background  W·H, true = photo background (true outside the work region too, where no head reaches)
     * @param count       true entries
     * @param superpixels SLIC's count
     * @param millis      time taken
     */
    public record Result(boolean[] background, int count, int superpixels, double millis) {}

    /** Features per superpixel: L, a, b, weighted texture. */
    private static final int F = 4;

    private HeadSegmentation() {
    }

    /** Segments {@code argb} (W·H, 0xAARRGGBB) given the face region's pixels {@code face}; no face: no background. */
    public static Result segment(int[] argb, int w, int h, boolean[] face) {
        long t0 = System.nanoTime();
        double sx = 0, sy = 0, sxx = 0, syy = 0;
        int nf = 0;
        for (int i = 0; i < w * h; i++) {
            if (!face[i]) continue;
            double x = i % w + 0.5, y = i / w + 0.5;
            sx += x; sy += y; sxx += x * x; syy += y * y; nf++;
        }
        if (nf < 16) return new Result(new boolean[w * h], 0, 0, (System.nanoTime() - t0) / 1e6);
        double cx = sx / nf, cy = sy / nf;
        double a = Math.max(1, 2 * Math.sqrt(Math.max(0, sxx / nf - cx * cx)));
        double b = Math.max(1, 2 * Math.sqrt(Math.max(0, syy / nf - cy * cy)));
        int x0 = clamp((int) Math.floor(cx - ROI_RHO * a), w), x1 = clamp((int) Math.ceil(cx + ROI_RHO * a), w);
        int y0 = clamp((int) Math.floor(cy - ROI_RHO * b), h), y1 = clamp((int) Math.ceil(cy + ROI_RHO * b), h);
        int rw = x1 - x0, rh = y1 - y0;
        int f = Math.max(1, (Math.max(rw, rh) + WORK_SIDE - 1) / WORK_SIDE);
        int ww = Math.max(1, rw / f), wh = Math.max(1, rh / f);
        Planar<GrayF32> rgb = new Planar<>(GrayF32.class, ww, wh, 3);
        float[] faceFrac = new float[ww * wh];
        for (int y = 0; y < wh; y++) {
            for (int x = 0; x < ww; x++) {
                double r = 0, g = 0, bl = 0;
                int fc = 0;
                for (int dy = 0; dy < f; dy++) {
                    for (int dx = 0; dx < f; dx++) {
                        int i = (y0 + y * f + dy) * w + x0 + x * f + dx;
                        int c = argb[i];
                        r += (c >> 16) & 255; g += (c >> 8) & 255; bl += c & 255;
                        if (face[i]) fc++;
                    }
                }
                double k = f * f;
                rgb.getBand(0).set(x, y, (float) (r / k));
                rgb.getBand(1).set(x, y, (float) (g / k));
                rgb.getBand(2).set(x, y, (float) (bl / k));
                faceFrac[y * ww + x] = (float) (fc / k);
            }
        }
        float[] workTexture = fineTexture(argb, w, x0, y0, ww, wh, f);
        ImageSuperpixels<Planar<GrayF32>> slic = FactoryImageSegmentation.slic(new ConfigSlic(regions(ww, wh), SPATIAL_WEIGHT),
                ImageType.pl(3, GrayF32.class));
        GrayS32 labels = new GrayS32(ww, wh);
        slic.segment(rgb, labels);
        int m = slic.getTotalSuperpixels();
        double[] lab = new double[F * m], rho = new double[m], faceShare = new double[m], cyS = new double[m];
        double[] faceRho = new double[m], side = new double[m];
        double hcy = cy - HEAD_SHIFT * b;
        int[] size = new int[m];
        float[] px = new float[3];
        for (int y = 0; y < wh; y++) {
            for (int x = 0; x < ww; x++) {
                int l = labels.get(x, y);
                ColorLab.rgbToLab((double) rgb.getBand(0).get(x, y), rgb.getBand(1).get(x, y), rgb.getBand(2).get(x, y), px);
                for (int c = 0; c < 3; c++) lab[F * l + c] += px[c];
                lab[F * l + 3] += workTexture[y * ww + x];
                double ix = x0 + (x + 0.5) * f, iy = y0 + (y + 0.5) * f;
                double headRho = Math.hypot((ix - cx) / (HEAD_WIDTH * a), (iy - hcy) / (HEAD_HEIGHT * b));
                rho[l] += iy > cy ? Math.min(headRho, Math.abs(ix - cx) / (NECK_WIDTH * a)) : headRho;
                faceRho[l] += Math.hypot((ix - cx) / a, (iy - cy) / b);
                cyS[l] += iy;
                side[l] += Math.abs(ix - cx) / a;
                faceShare[l] += faceFrac[y * ww + x];
                size[l]++;
            }
        }
        List<Integer> personSeeds = new ArrayList<>(), bgSeeds = new ArrayList<>();
        for (int l = 0; l < m; l++) {
            if (size[l] == 0) continue;
            for (int c = 0; c < F; c++) lab[F * l + c] /= size[l];
            rho[l] /= size[l]; faceRho[l] /= size[l]; cyS[l] /= size[l]; faceShare[l] /= size[l]; side[l] /= size[l];
            if (faceShare[l] > 0.5) personSeeds.add(l);
            else if (faceRho[l] < HAIR_RHO && cyS[l] < cy - HAIR_TOP * b && side[l] < HAIR_SIDE) personSeeds.add(l);
            else if (rho[l] >= BACKGROUND_RHO && cyS[l] < cy + b) bgSeeds.add(l);
        }
        textureFeature(lab, size, faceShare, m);
        List<Set<Integer>> adj = adjacency(labels, m);
        boolean[] bg = new boolean[m];
        double[] dataBg = new double[m];
        for (int l = 0; l < m; l++) {
            if (size[l] == 0 || faceShare[l] > 0.5) continue;
            double lb = Math.max(UNSEEN_BACKGROUND, likelihood(nearestDistance(lab, l, bgSeeds)));
            double lp = Math.max(UNSEEN_LIKELIHOOD, likelihood(nearestDistance(lab, l, personSeeds)));
            double prior = 1 / (1 + Math.exp(-(rho[l] - PRIOR_RHO) / PRIOR_WIDTH));
            prior = Math.min(1 - 1e-6, Math.max(1e-6, prior));
            // log-odds of background
            dataBg[l] = Math.log(Math.max(lb, 1e-12)) - Math.log(lp) + Math.log(prior) - Math.log(1 - prior);
            bg[l] = dataBg[l] > 0;
        }
        // the labelling of least energy: a minimum cut, face superpixels fixed to person
        SuperpixelCut cut = new SuperpixelCut(m);
        for (int l = 0; l < m; l++) {
            if (size[l] == 0) continue;
            if (faceShare[l] > 0.5) cut.unary(l, 0, Double.POSITIVE_INFINITY);
            else cut.unary(l, Math.max(0, dataBg[l]), Math.max(0, -dataBg[l]));
            for (int k : adj.get(l)) if (k > l && size[k] > 0) cut.pair(l, k, SMOOTHING * likelihood(distance(lab, l, k)));
        }
        bg = cut.solve();
        boolean[] reach = new boolean[m];
        ArrayDeque<Integer> q = new ArrayDeque<>();
        for (int l = 0; l < m; l++) if (size[l] > 0 && faceShare[l] > 0.5) { reach[l] = true; q.add(l); }
        while (!q.isEmpty()) {
            int l = q.poll();
            for (int k : adj.get(l)) if (!bg[k] && !reach[k]) { reach[k] = true; q.add(k); }
        }
        for (int l = 0; l < m; l++) if (!reach[l]) bg[l] = true;
        boolean[] out = new boolean[w * h];
        int count = 0;
        // outside the work region (ρ > ROI_RHO, well beyond the head ellipse) nothing is the head
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int i = y * w + x;
                if ((y < y0 || y >= y0 + wh * f || x < x0 || x >= x0 + ww * f) && !face[i]) { out[i] = true; count++; }
            }
        }
        double[] pl = new double[3];
        for (int y = y0; y < y0 + wh * f; y++) {
            int wy = Math.min(wh - 1, (y - y0) / f);
            for (int x = x0; x < x0 + ww * f; x++) {
                int i = y * w + x;
                if (face[i]) continue;
                int wx = Math.min(ww - 1, (x - x0) / f), l = labels.get(wx, wy);
                boolean isBg = bg[l];
                // along a label boundary each photo pixel takes the label of the closer superpixel colour
                double dOwn = -1;
                for (int dy = -1; dy <= 1; dy++) {
                    for (int dx = -1; dx <= 1; dx++) {
                        int nx = wx + dx, ny = wy + dy;
                        if (nx < 0 || ny < 0 || nx >= ww || ny >= wh) continue;
                        int k = labels.get(nx, ny);
                        if (bg[k] == bg[l]) continue;
                        if (dOwn < 0) {
                            int c = argb[i];
                            ColorLab.rgbToLab((c >> 16) & 255, (c >> 8) & 255, c & 255, pl);
                            dOwn = distance(pl, lab, l);
                        }
                        if (distance(pl, lab, k) < dOwn) isBg = bg[k];
                    }
                }
                if (isBg) { out[i] = true; count++; }
            }
        }
        return new Result(out, count, m, (System.nanoTime() - t0) / 1e6);
    }

    /** A copy of {@code argb} with the pixels {@code background} calls background blended half with magenta (a debug view). */
    public static int[] overlay(int[] argb, boolean[] background) {
        int[] out = argb.clone();
        for (int i = 0; i < out.length; i++) {
            if (!background[i]) continue;
            int c = out[i], r = (((c >> 16) & 255) + 255) / 2, g = ((c >> 8) & 255) / 2, b = ((c & 255) + 255) / 2;
            out[i] = 0xFF000000 | r << 16 | g << 8 | b;
        }
        return out;
    }

    private static int clamp(int v, int n) {
        return Math.max(0, Math.min(n, v));
    }

    private static double likelihood(double d) {
        return Math.exp(-d * d / (2 * COLOUR_SIGMA * COLOUR_SIGMA));
    }

    /** Colour distance of a photo pixel's Lab {@code p} to superpixel j's mean colour (texture is not a pixel's). */
    private static double distance(double[] p, double[] lab, int j) {
        double d0 = LIGHTNESS_WEIGHT * (p[0] - lab[F * j]), d1 = p[1] - lab[F * j + 1], d2 = p[2] - lab[F * j + 2];
        return Math.sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    }

    /** Distance of superpixels i and j: weighted Lab and the weighted log texture ratio. */
    private static double distance(double[] lab, int i, int j) {
        double d0 = LIGHTNESS_WEIGHT * (lab[F * i] - lab[F * j]);
        double d1 = lab[F * i + 1] - lab[F * j + 1], d2 = lab[F * i + 2] - lab[F * j + 2], d3 = lab[F * i + 3] - lab[F * j + 3];
        return Math.sqrt(d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3);
    }

    /**
     * Per work pixel the mean fine-scale gradient magnitude of the photo's luma over its f×f photo pixels (BoofCV's
     * Sobel gradient at the photo's own resolution, where strands of hair show and an out-of-focus wall does not).
     */
    /** The superpixel count for a work image of {@code ww} × {@code wh}: {@link #REGIONS}, fewer on a small photo. */
    static int regions(int ww, int wh) {
        return Math.max(1, Math.min(REGIONS, ww * wh / MIN_REGION_PIXELS));
    }

    private static float[] fineTexture(int[] argb, int w, int x0, int y0, int ww, int wh, int f) {
        GrayF32 luma = new GrayF32(ww * f, wh * f), dx = new GrayF32(ww * f, wh * f), dy = new GrayF32(ww * f, wh * f);
        for (int y = 0; y < luma.height; y++) {
            for (int x = 0; x < luma.width; x++) {
                int c = argb[(y0 + y) * w + x0 + x];
                luma.set(x, y, (float) (0.299 * ((c >> 16) & 255) + 0.587 * ((c >> 8) & 255) + 0.114 * (c & 255)));
            }
        }
        GImageDerivativeOps.gradient(DerivativeType.SOBEL, luma, dx, dy, BorderType.EXTENDED);
        float[] out = new float[ww * wh];
        for (int y = 0; y < luma.height; y++) {
            for (int x = 0; x < luma.width; x++) {
                float gx = dx.get(x, y), gy = dy.get(x, y);
                out[(y / f) * ww + x / f] += (float) Math.sqrt(gx * gx + gy * gy);
            }
        }
        for (int i = 0; i < out.length; i++) out[i] /= f * f;
        return out;
    }

    /**
     * Replaces each superpixel's mean gradient magnitude g (entry 3 of {@code lab}) by
     * {@link #TEXTURE_WEIGHT}·τ, τ = ln((g + ε) / (g_skin + ε)), g_skin the median over the face's superpixels and
     * ε = {@link #TEXTURE_FLOOR}: the texture relative to the same photo's skin, so a photo's sharpness, noise and
     * size cancel. Without face superpixels τ = 0 everywhere (texture plays no part).
     */
    private static void textureFeature(double[] lab, int[] size, double[] faceShare, int m) {
        double[] face = new double[m];
        int k = 0;
        for (int l = 0; l < m; l++) if (size[l] > 0 && faceShare[l] > 0.5) face[k++] = lab[F * l + 3];
        if (k == 0) {
            for (int l = 0; l < m; l++) lab[F * l + 3] = 0;
            return;
        }
        java.util.Arrays.sort(face, 0, k);
        double ref = face[k / 2] + TEXTURE_FLOOR;
        for (int l = 0; l < m; l++) lab[F * l + 3] = size[l] == 0 ? 0 : TEXTURE_WEIGHT * Math.log((lab[F * l + 3] + TEXTURE_FLOOR) / ref);
    }

    /** Mean distance from superpixel l to the {@link #NEAREST} nearest of {@code seeds} (infinite without seeds). */
    private static double nearestDistance(double[] lab, int l, List<Integer> seeds) {
        if (seeds.isEmpty()) return Double.POSITIVE_INFINITY;
        double[] best = new double[Math.min(NEAREST, seeds.size())];
        java.util.Arrays.fill(best, Double.POSITIVE_INFINITY);
        for (int s : seeds) {
            double d = distance(lab, l, s);
            for (int k = 0; k < best.length; k++) {
                if (d < best[k]) {
                    System.arraycopy(best, k, best, k + 1, best.length - k - 1);
                    best[k] = d;
                    break;
                }
            }
        }
        double sum = 0;
        for (double d : best) sum += d;
        return sum / best.length;
    }

    private static void link(List<Set<Integer>> adj, int a, int b) {
        if (a == b) return;
        adj.get(a).add(b);
        adj.get(b).add(a);
    }

    private static List<Set<Integer>> adjacency(GrayS32 labels, int m) {
        List<Set<Integer>> adj = new ArrayList<>();
        for (int l = 0; l < m; l++) adj.add(new HashSet<>());
        for (int y = 0; y < labels.height; y++) {
            for (int x = 0; x < labels.width; x++) {
                int a = labels.get(x, y);
                if (x + 1 < labels.width) link(adj, a, labels.get(x + 1, y));
                if (y + 1 < labels.height) link(adj, a, labels.get(x, y + 1));
            }
        }
        return adj;
    }
}
