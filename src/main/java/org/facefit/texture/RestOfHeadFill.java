package org.facefit.texture;

import boofcv.struct.image.InterleavedU8;
import java.util.List;
import org.facefit.image.Rgba;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.VertexNormals;
import org.facefit.param.MeshRegion;

/**
 * The rendering texture of a photo mapping: the photo with the pixels that only the rest of the head
 * uses and that cannot show that part of the head replaced by a smooth fill from the usable pixels
 * around them ({@link MembraneFill}).
 *
 * <p>Outside the face region the head gets UVs continuous with it ({@code param.RestOfHead}: the
 * annulus between the face border and the neck, solved in the plane inverted about the border's UV
 * centroid), so the jaw's sides, the neck and the back of the head sample whatever the photo shows
 * around the face: hair above it (fine), but below it the collar and the clothes, at the sides the
 * background. A frontal photo shows the head's surface only where it faces the camera, and skin only
 * where its colour is skin's. The rule, per texture pixel covered by a rest-of-head triangle (pixel
 * centres, {@link UvRaster}), is:
 * <pre>
 *   below the cut (y &lt; cutY):  unusable ⇔ n_z &lt; minForwardNormal ∨ chroma distance &gt; maxChromaDistance
 *                                          ∨ luma distance &gt; maxLumaDistance ∨ near background
 *   at or above it:           unusable ⇔ near background
 *                             ({@link Config#segment} false: warmth &lt; minWarmth ∧ Y ≥ median Y − darkLumaSigmas·σY)
 * </pre>
 * and never in the face guard; near background = within {@link #EDGE_MARGIN} face radii of what
 * {@link HeadSegmentation} calls background, so the fills take their colours from confident person pixels only.
 * y and n_z are the height and the forward (+z) component of the angle-weighted vertex normal
 * ({@link VertexNormals}) at the pixel's surface point ({@link RestCoverage}), cutY the height of the lowest
 * point of the mouth contour. Below the mouth the head is jaw and neck: only skin, seen from the front,
 * is usable (the collar, the clothes, the hidden underside of the jaw are not). Above it the head may
 * show hair of any colour, so only what the face-seeded segmentation calls background is replaced, and
 * those holes are filled first from the kept pixels above the cut (hair, scalp, ears), not from the face.
 * The colour rule alone (a pixel neither warm nor dark, {@link Config#RULE_ONLY}) takes white hair for
 * background and gold curtains for hair. The distances robust z-scores against the
 * face's skin ({@link SkinStatistics}: median and 1.4826·MAD of Cb, Cr and Y over the pixels the face
 * region's triangles cover). The face guard is every pixel inside the face border's UV polygon or
 * covered by a face triangle (grown by {@link Config#faceGuardPx}, 0 by default): those pixels stay
 * bit-identical. Pixels no triangle covers within
 * {@link Config#bleedPx} of a filled pixel are filled as well, so mipmapped samples at the annulus's
 * outer edge do not pull the clothes back in. Known (source) pixels are the pixels some triangle
 * covers that the rule keeps.
 *
 * <p>Use: {@link #prepare(InterleavedU8, Mesh, MappingSnapshot, Config)} after the mapping settled (the
 * UVs of the rest of the head change only when a face-border point moves); {@link Result#texture()}
 * goes to the 3D view and the exported OBJ, the photo stays what the operator picks points on.
 */
public final class RestOfHeadFill {
    /**
     * A forward normal component below 0.25 (the surface turned more than 75.5° away from a frontal
     * camera): a photo shows such a surface foreshortened at least 4×, if at all — below the mouth that
     * is the underside of the jaw and the neck's sides, which the photo hides behind the chin.
     */
    public static final double MIN_FORWARD_NORMAL = 0.25;
    /**
     * Chroma farther than 4 robust σ from the face's skin median: not skin. (Measured on the default
     * portrait: the cheeks and chin lie within 2.5σ, the white collar and the black suit beyond 6σ;
     * 4 leaves room for the neck's shading.)
     */
    public static final double MAX_CHROMA_DISTANCE = 4.0;
    /**
     * Luma farther than 6 robust σ from the skin's median: a white or black area whose chroma happens to
     * be near skin's (neutral grey is, when the skin is pale). Looser than the chroma bound since the
     * neck below the chin is in shadow in most portraits.
     */
    public static final double MAX_LUMA_DISTANCE = 6.0;

    /**
     * Above the cut, a pixel whose chroma has less than half the skin's warmth
     * ({@link SkinStatistics#warmth}) is background: on the default portrait the grey wall measures
     * 0.15–0.31, the blond hair 0.87 and the skin 1.
     */
    public static final double MIN_WARMTH = 0.5;
    /**
     * Above the cut, pixels darker than the skin's median luma minus 2 robust σ are kept whatever their
     * chroma: dark (black, dark brown) hair is neutral too, but a photo's background seldom is that dark.
     */
    public static final double DARK_LUMA_SIGMAS = 2.0;

    /**
     * Rest-of-head pixels within this many face radii of what the segmentation calls background are no fill
     * source and are filled themselves: a superpixel boundary is a few work pixels coarse and the photo pixels
     * along a person's outline mix hair or skin with the wall (a fringe that membrane fills average in and hair
     * copies repeat). 0.08 face radii is about 2 work pixels of the segmentation ({@link HeadSegmentation#ROI_RHO}
     * face radii over {@link HeadSegmentation#WORK_SIDE} pixels: 0.027 face radii each) plus the mixed pixels.
     */
    public static final double EDGE_MARGIN = 0.08;
    /** The margin is at least this many pixels (a small photo's boundary pixels still mix). */
    public static final int MIN_EDGE_MARGIN_PX = 2;

    /**
     * Settings of the rule and the fill.
     *
     * @param minForwardNormal  below: the surface is turned away from the camera (see {@link #MIN_FORWARD_NORMAL})
     * @param maxChromaDistance above: not skin (see {@link #MAX_CHROMA_DISTANCE})
     * @param maxLumaDistance   above: not skin (see {@link #MAX_LUMA_DISTANCE})
     * @param minWarmth         above the cut: a pixel less warm than this is background (see {@link #MIN_WARMTH})
     * @param darkLumaSigmas    above the cut: pixels darker than median − this·σY are kept (see {@link #DARK_LUMA_SIGMAS})
     * @param faceGuardPx       growth in pixels of the face's pixels that are never changed: 0, the default, keeps
     *                          exactly the pixels inside the face border's polygon and under face triangles; 1 would
     *                          also keep bilinear samples within half a pixel of the border exact, but keeps the
     *                          photo's background line along the cheek that the face border's pixels touch (on the
     *                          default portrait a light streak on the jaw's side, stretched by the rest-of-head map)
     * @param bleedPx           uncovered pixels within this distance (pixels, Chebyshev) of a filled one are filled too
     * @param sweeps            Gauss–Seidel sweeps of {@link MembraneFill}
     * @param segment           above the cut, decide by the person / background segmentation of the photo
     *                          ({@link HeadSegmentation}) instead of the warmth rule
     */
    public record Config(double minForwardNormal, double maxChromaDistance, double maxLumaDistance,
                         double minWarmth, double darkLumaSigmas, int faceGuardPx, int bleedPx, int sweeps, boolean segment) {
        public static final Config DEFAULT = new Config(MIN_FORWARD_NORMAL, MAX_CHROMA_DISTANCE, MAX_LUMA_DISTANCE,
                MIN_WARMTH, DARK_LUMA_SIGMAS, 0, 8, MembraneFill.DEFAULT_SWEEPS, true);
        /** {@link #DEFAULT} with the warmth rule above the cut (no segmentation). */
        public static final Config RULE_ONLY = new Config(MIN_FORWARD_NORMAL, MAX_CHROMA_DISTANCE, MAX_LUMA_DISTANCE,
                MIN_WARMTH, DARK_LUMA_SIGMAS, 0, 8, MembraneFill.DEFAULT_SWEEPS, false);

        /** Throws IllegalArgumentException naming the first invalid setting. */
        public Config checkValidity() {
            if (!(minForwardNormal >= -1 && minForwardNormal <= 1)) throw new IllegalArgumentException("minForwardNormal "
                    + minForwardNormal + " outside [-1, 1]");
            if (!(maxChromaDistance > 0)) throw new IllegalArgumentException("maxChromaDistance " + maxChromaDistance + " must be > 0");
            if (!(maxLumaDistance > 0)) throw new IllegalArgumentException("maxLumaDistance " + maxLumaDistance + " must be > 0");
            if (faceGuardPx < 0 || bleedPx < 0 || sweeps < 0) throw new IllegalArgumentException(
                    "faceGuardPx, bleedPx and sweeps must be ≥ 0");
            return this;
        }
    }

    /**
     * What {@link #prepare} made.
     *
     * @param texture     the rendering texture (a new image; the photo is not changed)
     * @param restPixels  pixels covered by rest-of-head triangles outside the face guard
     * @param filled      pixels filled because the rule calls them unusable
     * @param bled        uncovered pixels filled next to them ({@link Config#bleedPx})
     * @param cutY        the height below which the rule applies (mesh units)
     * @param skin        the face's skin statistics (null when the face covers no pixel: nothing filled)
     * @param filledMask  W·H, true where the texture differs from the photo (filled or bled)
     * @param usedPixels  pixels some head triangle covers (face or rest of the head)
     * @param segmentationBackgroundUsed of those, the pixels the segmentation calls background that the texture
     *                    still shows as the photo has them (a self-check of the fill: 0 unless the face guard keeps some)
     * @param backgroundShare of the used pixels, the summed share of their colour that comes from photo pixels the
     *                    independent {@link BackgroundCheck} calls background: 1 for a pixel shown as the photo has
     *                    it where the check says background, the fill's weight of such pixels for a filled one
     * @param segmentation the segmentation (null without {@link Config#segment} or without face pixels)
     */
    public record Result(InterleavedU8 texture, int restPixels, int filled, int bled, double cutY, SkinStatistics skin,
                         boolean[] filledMask, int usedPixels, int segmentationBackgroundUsed, double backgroundShare,
                         HeadSegmentation.Result segmentation) {
        /**
         * backgroundShare / usedPixels (0 when nothing is used): the fraction of the texels the head samples whose
         * colour comes from photo background as the independent check sees it.
         */
        public double backgroundTexelFraction() {
            return usedPixels == 0 ? 0 : backgroundShare / usedPixels;
        }
    }

    private RestOfHeadFill() {
    }

    /**
     * The rendering texture for the current mapping in {@code snapshot}: face triangles =
     * {@link MappingSnapshot#regionTriangles()}, UVs = {@link MappingSnapshot#uv()}, cutY =
     * {@link #cutHeight}.
     */
    public static Result prepare(InterleavedU8 photo, Mesh mesh, MappingSnapshot snapshot, Config config) {
        return prepare(photo, mesh, snapshot.uv(), snapshot.regionTriangles(), cutHeight(snapshot.contours()), config);
    }

    /**
     * The lowest height of the mouth contour (MOUTH_OUTER, else MOUTH_INNER) in {@code contours};
     * without a mouth contour the mean height of the first contour (the region's border): the face's middle.
     */
    public static double cutHeight(List<MappingSnapshot.Contour> contours) {
        for (String name : new String[] {"MOUTH_OUTER", "MOUTH_INNER"}) {
            for (MappingSnapshot.Contour c : contours) {
                if (!c.name().equals(name)) continue;
                double min = Double.POSITIVE_INFINITY;
                for (int k = 1; k < c.points3d().length; k += 3) min = Math.min(min, c.points3d()[k]);
                return min;
            }
        }
        if (contours.isEmpty()) throw new IllegalArgumentException("the mapping has no contour");
        double[] p = contours.get(0).points3d();
        double s = 0;
        for (int k = 1; k < p.length; k += 3) s += p[k];
        return s / (p.length / 3);
    }

    /**
     * The lowest height of the vertices {@code mouth} (a mouth contour's chain) at {@code positions}
     * (#V by 3): the cut for {@link #prepare(InterleavedU8, Mesh, double[], int[], double, Config)}.
     */
    public static double cutHeight(double[] positions, int[] mouth) {
        if (mouth.length == 0) throw new IllegalArgumentException("the mouth contour has no vertex");
        double min = Double.POSITIVE_INFINITY;
        for (int v : mouth) min = Math.min(min, positions[3 * v + 1]);
        return min;
    }

    /**
     * The rendering texture: {@code photo} with the unusable rest-of-head pixels filled (see the class
     * comment).
     *
     * @param uv              #V by 2 UVs of the whole head (OBJ convention, v up)
     * @param faceTriangleIds the face region's triangles (their pixels and the polygon of their outer
     *                        boundary loop are kept)
     * @param cutY            the rule applies below this height (mesh units)
     */
    public static Result prepare(InterleavedU8 photo, Mesh mesh, double[] uv, int[] faceTriangleIds, double cutY, Config config) {
        config.checkValidity();
        if (uv.length != 2 * mesh.vertexCount()) throw new IllegalArgumentException("uv has " + uv.length / 2 + " vertices, the mesh "
                + mesh.vertexCount());
        int w = photo.width, h = photo.height, n = w * h;
        int[] src = Rgba.toArgb(photo);
        int[] tris = mesh.triangles();
        double[] pos = mesh.positions();
        boolean[] isFace = new boolean[mesh.triangleCount()];
        for (int t : faceTriangleIds) isFace[t] = true;

        boolean[] faceCovered = new boolean[n];
        for (int t : faceTriangleIds) UvRaster.triangle(uv, tris, t, w, h, (x, y, b0, b1, b2) -> faceCovered[y * w + x] = true);
        boolean[] guard = faceCovered.clone();
        if (faceTriangleIds.length > 0) UvRaster.polygon(uv, MeshRegion.of(mesh, faceTriangleIds).outerLoop(pos), w, h, guard);
        guard = dilate(guard, w, h, config.faceGuardPx(), null);
        SkinStatistics skin = SkinStatistics.of(photo, faceCovered);
        int[] out = src.clone();
        boolean[] changed = new boolean[n];
        if (skin == null) return new Result(Rgba.fromArgb(w, h, out), 0, 0, 0, cutY, null, changed, 0, 0, 0, null);
        HeadSegmentation.Result seg = config.segment() ? HeadSegmentation.segment(src, w, h, faceCovered) : null;
        boolean[] nearBg = seg == null ? null : dilate(seg.background(), w, h, edgeMargin(faceCovered), null);

        double[] normals = VertexNormals.compute(mesh);
        RestCoverage cover = RestCoverage.of(mesh, uv, isFace, normals, w, h);
        float[] bestNz = cover.nz(), bestY = cover.y();
        boolean[] known = new boolean[n], hole = new boolean[n];
        int rest = 0, filled = 0;
        for (int i = 0; i < n; i++) {
            boolean restCovered = !Float.isNaN(bestNz[i]);
            if (faceCovered[i]) { known[i] = true; continue; }
            if (!restCovered) continue;
            boolean below = bestY[i] < cutY;
            boolean segBg = seg != null && nearBg[i];
            boolean unusable = seg != null && !below ? segBg : segBg || unusable(src[i], below, bestNz[i], skin, config);
            if (!guard[i]) rest++;
            if (!unusable) known[i] = true;
            else if (!guard[i]) { hole[i] = true; filled++; }
        }
        // uncovered pixels next to the holes: filled too, so mipmap levels do not bring the clothes back
        boolean[] usedOrGuard = new boolean[n];
        for (int i = 0; i < n; i++) usedOrGuard[i] = guard[i] || faceCovered[i] || !Float.isNaN(bestNz[i]);
        boolean[] grown = dilate(hole, w, h, config.bleedPx(), usedOrGuard);
        int bled = 0;
        for (int i = 0; i < n; i++) if (grown[i] && !hole[i] && !usedOrGuard[i]) { hole[i] = true; bled++; }
        boolean[] filledAll = hole.clone();
        // the independent check's background, carried through every fill as a grey level (255: all background)
        boolean[] checkBg = BackgroundCheck.classify(src, w, h, faceCovered);
        int[] share = new int[n];
        for (int i = 0; i < n; i++) share[i] = checkBg[i] ? 0xFFFFFFFF : 0xFF000000;
        int[][] asPhoto = {src, share.clone()};
        if (seg != null) {
            fillAboveFromHead(photo, new int[][] {out, share}, known, hole, faceCovered, bestNz, bestY, cutY, skin, checkBg, config);
        }
        MembraneFill.fill(out, w, h, known, hole, config.sweeps());
        MembraneFill.fill(share, w, h, known, hole, config.sweeps());
        boolean[] faceVertex = OpeningCaps.faceVertices(mesh, faceTriangleIds);
        double[] view = MirrorFill.viewDirection(pos, uv, faceVertex, normals, w, h);
        HeadReprojection.Result seen = HeadReprojection.apply(new int[][] {out, share}, w, h, mesh, uv, isFace, guard, normals, cutY,
                seg == null ? null : seg.background(), filledAll, asPhoto);
        if (seen != null) for (int i = 0; i < n; i++) if (seen.changed()[i]) filledAll[i] = true;
        if (view != null) {
            int[] mirror = MirrorFill.mirror(mesh);
            boolean[] copied = MirrorFill.apply(new int[][] {out, share}, w, h, mesh, uv, isFace, guard, mirror, normals, view);
            for (int i = 0; i < n; i++) if (copied[i]) filledAll[i] = true;
        }
        System.arraycopy(filledAll, 0, changed, 0, n);
        int used = 0, bgUsed = 0;
        double bgShare = 0;
        for (int i = 0; i < n; i++) {
            if (!faceCovered[i] && Float.isNaN(bestNz[i])) continue;
            used++;
            if (seg != null && seg.background()[i] && !filledAll[i]) bgUsed++;
            bgShare += (share[i] & 255) / 255.0;
        }
        return new Result(Rgba.fromArgb(w, h, out), rest, filled, bled, cutY, skin, changed, used, bgUsed, bgShare, seg);
    }

    /**
     * With the segmentation, the holes above the cut are filled first from the kept rest-of-head pixels above
     * the cut only (hair, scalp, ears: what the segmentation calls person around the face), not from the
     * face's skin: when the person has hair ({@link HairFill#evidence}, on the cap) by copies of the hair, the rest smoothly from
     * those pixels ({@link MembraneFill}); those holes then count as known for the second fill (below the cut,
     * and the bled pixels). Without such pixels nothing happens here. {@code images[0]} is the texture (its
     * colours decide what is hair), every image gets the same fill.
     *
     * <p>A hair copy repeats its source pixel over many texels, where a membrane fill averages it with its
     * neighbours: a mixed pixel of the hair's fringe (wisps against a wall of nearly their colour) that passes for
     * hair is spread undiluted over the cap. So a hair pixel is a copy source only when {@code doubted}, the
     * independent {@link BackgroundCheck}'s background, does not contain it as well: both classifiers must call it
     * person. Such pixels stay membrane sources, and the decision whether the person has hair is unchanged.
     */
    private static void fillAboveFromHead(InterleavedU8 photo, int[][] images, boolean[] known, boolean[] hole,
                                          boolean[] faceCovered, float[] bestNz, float[] bestY, double cutY, SkinStatistics skin,
                                          boolean[] doubted, Config config) {
        int w = photo.width, h = photo.height, n = w * h, sources = 0;
        boolean[] headKnown = new boolean[n], above = new boolean[n], notSkin = new boolean[n];
        for (int i = 0; i < n; i++) {
            if (Float.isNaN(bestNz[i]) || bestY[i] < cutY) continue;
            if (known[i] && !faceCovered[i]) {
                headKnown[i] = true;
                sources++;
                int c = images[0][i];
                notSkin[i] = skin.chromaDistance(c) > config.maxChromaDistance() || skin.lumaDistance(c) > config.maxLumaDistance();
            } else if (hole[i]) above[i] = true;
        }
        if (sources == 0) return;
        HairFill.Evidence evidence = HairFill.evidence(Rgba.toArgb(photo), w, h, faceCovered);
        boolean[] candidates = notSkin.clone();
        for (int i = 0; i < n; i++) if (headKnown[i] && evidence.cap()[i] && evidence.textured()[i]) candidates[i] = true;
        boolean[] hair = hairPixels(photo, candidates, faceCovered, config);
        double share = evidence.share(hair, headKnown);
        if (share >= HairFill.MIN_HAIR_SHARE) {
            // a person with hair: above the cut only hair and skin are the head's; the rest (a wall the
            // segmentation kept between the hair and a curtain) is a hole too, filled with hair
            for (int i = 0; i < n; i++) {
                if (headKnown[i] && candidates[i] && !hair[i]) {
                    headKnown[i] = false;
                    known[i] = false;
                    hole[i] = true;
                    above[i] = true;
                }
            }
            boolean[] copySource = new boolean[n];
            for (int i = 0; i < n; i++) copySource[i] = hair[i] && !doubted[i];
            boolean[] haired = HairFill.fill(images, w, h, copySource, above);
            for (int i = 0; i < n; i++) {
                if (!haired[i]) continue;
                above[i] = false;
                headKnown[i] = true;
                known[i] = true;
                hole[i] = false;
            }
        }
        for (int[] image : images) MembraneFill.fill(image, w, h, headKnown, above, config.sweeps());
        for (int i = 0; i < n; i++) if (above[i]) { known[i] = true; hole[i] = false; }
    }

    /**
     * The person's hair among the kept non-skin pixels above the cut: the colour of those within
     * {@link HairFill#BAND} face radii of the face's pixels (what lies right above the forehead and beside the
     * temples is hair when the person has hair), as robust statistics ({@link SkinStatistics}); hair is every
     * candidate within the rule's chroma and luma bounds of that colour, so a curtain the segmentation kept does
     * not pass for hair.
     */
    static boolean[] hairPixels(InterleavedU8 photo, boolean[] candidates, boolean[] faceCovered, Config config) {
        int w = photo.width, h = photo.height, n = w * h, facePixels = 0;
        for (boolean b : faceCovered) if (b) facePixels++;
        int band = (int) Math.ceil(HairFill.BAND * Math.sqrt(facePixels / Math.PI));
        boolean[] near = dilate(faceCovered, w, h, band, null);
        boolean[] seed = new boolean[n];
        for (int i = 0; i < n; i++) seed[i] = candidates[i] && near[i];
        SkinStatistics hairColour = SkinStatistics.of(photo, seed);
        boolean[] hair = new boolean[n];
        if (hairColour == null) return hair;
        int[] argb = Rgba.toArgb(photo);
        for (int i = 0; i < n; i++) {
            hair[i] = candidates[i] && hairColour.chromaDistance(argb[i]) <= config.maxChromaDistance()
                    && hairColour.lumaDistance(argb[i]) <= config.maxLumaDistance();
        }
        return hair;
    }

    /**
     * The margin, in pixels, of {@link #EDGE_MARGIN} face radii (√(face pixels / π)), at least
     * {@link #MIN_EDGE_MARGIN_PX}.
     */
    static int edgeMargin(boolean[] faceCovered) {
        int facePixels = 0;
        for (boolean b : faceCovered) if (b) facePixels++;
        return Math.max(MIN_EDGE_MARGIN_PX, (int) Math.round(EDGE_MARGIN * Math.sqrt(facePixels / Math.PI)));
    }

    /** The rule of the class comment for one pixel of colour {@code argb}. */
    static boolean unusable(int argb, boolean belowCut, double nz, SkinStatistics skin, Config config) {
        if (belowCut) {
            return nz < config.minForwardNormal() || skin.chromaDistance(argb) > config.maxChromaDistance()
                    || skin.lumaDistance(argb) > config.maxLumaDistance();
        }
        return skin.warmth(argb) < config.minWarmth()
                && SkinStatistics.luma(argb) >= skin.medianY() - config.darkLumaSigmas() * skin.sigmaY();
    }

    /** {@code mask} grown by {@code r} pixels through unblocked pixels: {@link PixelMasks#dilate}. */
    static boolean[] dilate(boolean[] mask, int w, int h, int r, boolean[] blocked) {
        return PixelMasks.dilate(mask, w, h, r, blocked);
    }
}
