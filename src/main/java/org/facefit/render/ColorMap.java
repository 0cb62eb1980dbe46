package org.facefit.render;

/**
 * Maps a value in [0, 1] to an sRGB colour (0xRRGGBB) for the per-triangle overlay (e.g. a distortion
 * heat-map). The renderer samples it into a 256-entry lookup texture.
 */
@FunctionalInterface
public interface ColorMap {
    /** Colour for {@code t} in [0, 1] (callers clamp). */
    int rgb(double t);

    /** Blue (0) through white (0.5) to red (1): for signed or centred quantities. */
    ColorMap BLUE_WHITE_RED = t -> t < 0.5
            ? lerp(0x3B4CC0, 0xF2F2F2, t / 0.5)
            : lerp(0xF2F2F2, 0xB40426, (t - 0.5) / 0.5);

    /** Dark blue, teal, green, yellow (viridis-like, piecewise linear): for magnitudes. */
    ColorMap HEAT = t -> {
        int[] stops = {0x440154, 0x3B528B, 0x21918C, 0x5EC962, 0xFDE725};
        double s = Math.max(0, Math.min(1, t)) * (stops.length - 1);
        int i = Math.min(stops.length - 2, (int) s);
        return lerp(stops[i], stops[i + 1], s - i);
    };

    /** Linear blend of two 0xRRGGBB colours. */
    static int lerp(int a, int b, double t) {
        double u = Math.max(0, Math.min(1, t));
        int r = (int) Math.round(((a >> 16) & 255) * (1 - u) + ((b >> 16) & 255) * u);
        int g = (int) Math.round(((a >> 8) & 255) * (1 - u) + ((b >> 8) & 255) * u);
        int bl = (int) Math.round((a & 255) * (1 - u) + (b & 255) * u);
        return (r << 16) | (g << 8) | bl;
    }
}
