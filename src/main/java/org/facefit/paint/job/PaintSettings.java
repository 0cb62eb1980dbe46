package org.facefit.paint.job;

import org.facefit.paint.AnalogyParams;

/**
 * Sizes and parameters of a painting.
 *
 * @param textureSize side of the square texture, in pixels
 * @param portraitSize side of the square portraits A and B the analogies run on, in pixels
 * @param analogy the image-analogy parameters (seed included)
 */
public record PaintSettings(int textureSize, int portraitSize, AnalogyParams analogy) {
    /** Smallest and largest texture and portrait sides accepted. */
    public static final int MIN_SIZE = 64, MAX_TEXTURE = 4096, MAX_PORTRAIT = 1024;

    public PaintSettings {
        if (textureSize < MIN_SIZE || textureSize > MAX_TEXTURE) {
            throw new IllegalArgumentException("texture size must be between " + MIN_SIZE + " and " + MAX_TEXTURE
                    + ", got " + textureSize);
        }
        if (portraitSize < MIN_SIZE || portraitSize > MAX_PORTRAIT) {
            throw new IllegalArgumentException("portrait size must be between " + MIN_SIZE + " and " + MAX_PORTRAIT
                    + ", got " + portraitSize);
        }
    }

    /** A 1024 × 1024 texture from 256 × 256 portraits, the analogy's defaults. */
    public static PaintSettings defaults() {
        return new PaintSettings(1024, 256, AnalogyParams.defaults());
    }

    public PaintSettings withSeed(long seed) {
        return new PaintSettings(textureSize, portraitSize, analogy.withSeed(seed));
    }
}
