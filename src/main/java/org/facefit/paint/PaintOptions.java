package org.facefit.paint;

/**
 * Options of {@link FacePainter#paint}.
 *
 * @param textureSize side of the square texture painted, in texels ({@value #MIN_TEXTURE}–{@value #MAX_TEXTURE})
 * @param params      the analogy parameters of every component (its seed makes the result repeatable)
 * @param threads     components painted at once (1 = one after the other); the result does not depend on it
 * @param margin      overlap margin of the components, as a fraction of the outer-eye distance
 */
public record PaintOptions(int textureSize, AnalogyParams params, int threads, double margin) {
    public static final int MIN_TEXTURE = 64;
    public static final int MAX_TEXTURE = 2048;
    /** Default overlap margin: 15 % of the outer-eye distance (18 texels of a 512 texture). */
    public static final double DEFAULT_MARGIN = 0.15;

    public PaintOptions {
        if (textureSize < MIN_TEXTURE || textureSize > MAX_TEXTURE) {
            throw new PaintInputException("texture size " + textureSize + " is outside " + MIN_TEXTURE + "–" + MAX_TEXTURE);
        }
        if (threads < 1) throw new PaintInputException("threads must be at least 1, got " + threads);
        if (!(margin >= 0 && margin <= 1)) throw new PaintInputException("margin must be in [0, 1], got " + margin);
    }

    /** 512 texels, the default analogy, every available core, the default margin. */
    public static PaintOptions defaults() {
        return new PaintOptions(512, AnalogyParams.defaults(), Math.max(1, Runtime.getRuntime().availableProcessors()),
                DEFAULT_MARGIN);
    }

    public PaintOptions withTextureSize(int s) { return new PaintOptions(s, params, threads, margin); }

    public PaintOptions withParams(AnalogyParams p) { return new PaintOptions(textureSize, p, threads, margin); }

    public PaintOptions withThreads(int t) { return new PaintOptions(textureSize, params, t, margin); }
}
