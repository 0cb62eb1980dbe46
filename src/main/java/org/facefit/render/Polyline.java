package org.facefit.render;

/**
 * A model-space polyline overlay (a template curve, a contour on the mesh).
 *
 * @param xyz         #P by 3 points, flat
 * @param rgb         colour 0xRRGGBB
 * @param widthPixels line width in pixels
 * @param closed      joins the last point to the first
 * @param onTop       drawn over everything; otherwise depth-tested against the surface with a small
 *                    offset towards the eye, so that curves lying on the mesh stay visible
 */
public record Polyline(double[] xyz, int rgb, float widthPixels, boolean closed, boolean onTop) {
    public Polyline {
        if (xyz == null || xyz.length % 3 != 0) throw new IllegalArgumentException("polyline points must be #P by 3");
        if (!(widthPixels > 0)) throw new IllegalArgumentException("polyline width must be positive, got " + widthPixels);
        xyz = xyz.clone();
    }

    public int pointCount() {
        return xyz.length / 3;
    }
}
