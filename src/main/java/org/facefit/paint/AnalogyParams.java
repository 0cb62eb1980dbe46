package org.facefit.paint;

/**
 * Parameters of an image analogy (Hertzmann et al. 2001, §3.1–3.2).
 *
 * @param levels        Gaussian pyramid levels (at most; fewer when the images get smaller than
 *                      {@link ImageAnalogy#MIN_LEVEL_SIZE} pixels)
 * @param fineSize      side of the neighbourhood at the current level (odd; 5 in the paper)
 * @param coarseSize    side of the neighbourhood at the next coarser level (odd; 3 in the paper)
 * @param kappa         coherence parameter κ: the coherence match wins while
 *                      d_coh ≤ d_app (1 + 2^(l−L) κ) (§3.2)
 * @param searchNodes   kd-tree leaves looked at per approximate nearest-neighbour query
 * @param trees         trees of the randomised kd-forest
 * @param seed          seed of the randomised kd-forest; equal seeds give equal results
 * @param remapLuminance match the mean and standard deviation of A's luminance to B's (§3.4)
 * @param colour        how B′ gets its colour
 * @param candidates    approximate nearest neighbours judged per pixel (the best of them after the reuse penalty)
 * @param reuse         reuse penalty β: a candidate p costs d (1 + β max(0, n(p) − n̄) / n̄), n(p) the pixels already
 *                      copied from p at this level and n̄ = max(1, target pixels ÷ source pixels) its fair share, so
 *                      the synthesis spreads its copies over the example instead of tiling one patch (0 for none)
 */
public record AnalogyParams(int levels, int fineSize, int coarseSize, double kappa, int searchNodes, int trees,
                            long seed, boolean remapLuminance, ColourMode colour, int candidates, double reuse) {

    /** Where the colour of B′ comes from. */
    public enum ColourMode {
        /** B′(q) = A′(p): the example's colours are copied (the photo as palette). */
        COPY_EXAMPLE,
        /** Luminance from A′(p), chrominance (YIQ's I and Q) kept from B (§3.4, colour filters aside). */
        KEEP_TARGET_CHROMA
    }

    public AnalogyParams {
        if (levels < 1) throw new IllegalArgumentException("levels must be at least 1, got " + levels);
        if (fineSize < 3 || fineSize % 2 == 0) throw new IllegalArgumentException("fineSize must be odd >= 3");
        if (coarseSize < 1 || coarseSize % 2 == 0) throw new IllegalArgumentException("coarseSize must be odd >= 1");
        if (kappa < 0) throw new IllegalArgumentException("kappa must be >= 0, got " + kappa);
        if (searchNodes < 1 || trees < 1) throw new IllegalArgumentException("searchNodes and trees must be >= 1");
        if (candidates < 1) throw new IllegalArgumentException("candidates must be >= 1, got " + candidates);
        if (!(reuse >= 0)) throw new IllegalArgumentException("reuse must be >= 0, got " + reuse);
    }

    /**
     * The paper's neighbourhoods (5×5 fine, 3×3 coarse), three levels, κ = 0.5, one seeded kd-tree searching
     * 32 leaves for {@value #DEFAULT_CANDIDATES} candidates, luminance remapping, reuse penalty
     * {@value #DEFAULT_REUSE}.
     */
    public static AnalogyParams defaults() {
        return new AnalogyParams(3, 5, 3, 0.5, 32, 1, 1L, true, ColourMode.COPY_EXAMPLE, DEFAULT_CANDIDATES, DEFAULT_REUSE);
    }

    /** Candidates of the approximate search by default. */
    public static final int DEFAULT_CANDIDATES = 6;
    /** Reuse penalty by default: a pixel used twice its fair share of times costs twice its distance. */
    public static final double DEFAULT_REUSE = 1;

    public AnalogyParams withSeed(long s) {
        return new AnalogyParams(levels, fineSize, coarseSize, kappa, searchNodes, trees, s, remapLuminance, colour, candidates, reuse);
    }

    public AnalogyParams withNodes(int n) {
        return new AnalogyParams(levels, fineSize, coarseSize, kappa, n, trees, seed, remapLuminance, colour, candidates, reuse);
    }

    public AnalogyParams withKappa(double k) {
        return new AnalogyParams(levels, fineSize, coarseSize, k, searchNodes, trees, seed, remapLuminance, colour, candidates, reuse);
    }

    public AnalogyParams withColour(ColourMode c) {
        return new AnalogyParams(levels, fineSize, coarseSize, kappa, searchNodes, trees, seed, remapLuminance, c, candidates, reuse);
    }

    public AnalogyParams withReuse(double r) {
        return new AnalogyParams(levels, fineSize, coarseSize, kappa, searchNodes, trees, seed, remapLuminance, colour,
                candidates, r);
    }

    public AnalogyParams withCandidates(int k) {
        return new AnalogyParams(levels, fineSize, coarseSize, kappa, searchNodes, trees, seed, remapLuminance, colour,
                k, reuse);
    }

    public AnalogyParams withLevels(int l) {
        return new AnalogyParams(l, fineSize, coarseSize, kappa, searchNodes, trees, seed, remapLuminance, colour, candidates, reuse);
    }
}
