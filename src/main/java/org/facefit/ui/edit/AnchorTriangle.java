package org.facefit.ui.edit;

import java.util.List;
import java.util.Map;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.Correspondences;
import org.facefit.correspond.FeatureContour;

/**
 * Three anchor points on the photo that carry the whole point set: when the operator drags an anchor,
 * every texture point keeps its barycentric coordinates in the anchor triangle, so the set follows
 * the unique affine map that takes the three anchors to their new places (translation, scale,
 * rotation and shear together). Anchors default to the centres of the left eye, the right eye and
 * the mouth contours, or to three corners of the set's bounding box when those are missing.
 * Plain numbers, no Swing.
 */
final class AnchorTriangle {
    /** Triangles thinner than this (twice the area over the squared longest side) cannot carry a set. */
    static final double MIN_SHAPE = 1e-3;

    private AnchorTriangle() {
    }

    /** Anchors {x0, y0, x1, y1, x2, y2} for the set {@code ids} of {@code all}. */
    static double[] defaultAnchors(Correspondences all, List<FeatureContour> contours, Iterable<Integer> ids) {
        double[] a = new double[6];
        FeatureContour.Name[] names = {FeatureContour.Name.LEFT_EYE, FeatureContour.Name.RIGHT_EYE, FeatureContour.Name.MOUTH_INNER};
        int found = 0;
        for (int k = 0; k < 3; k++) {
            for (FeatureContour c : contours) {
                if (c.name() != names[k] || c.size() == 0) continue;
                double sx = 0, sy = 0;
                for (int id : c.ids()) {
                    sx += all.byId(id).texture().x();
                    sy += all.byId(id).texture().y();
                }
                a[2 * k] = sx / c.size();
                a[2 * k + 1] = sy / c.size();
                found++;
                break;
            }
        }
        if (found == 3 && shape(a) > MIN_SHAPE) return a;
        double minX = Double.POSITIVE_INFINITY, minY = minX, maxX = Double.NEGATIVE_INFINITY, maxY = maxX;
        for (int id : ids) {
            Correspondence c = all.byId(id);
            minX = Math.min(minX, c.texture().x());
            maxX = Math.max(maxX, c.texture().x());
            minY = Math.min(minY, c.texture().y());
            maxY = Math.max(maxY, c.texture().y());
        }
        if (!(maxX > minX)) maxX = minX + 1;
        if (!(maxY > minY)) maxY = minY + 1;
        return new double[] {minX, minY, maxX, minY, (minX + maxX) / 2, maxY};
    }

    /** Twice the signed area over the squared longest side: 0 for three points on a line. */
    static double shape(double[] a) {
        double cross = (a[2] - a[0]) * (a[5] - a[1]) - (a[4] - a[0]) * (a[3] - a[1]);
        double l = Math.max(sq(a[2] - a[0], a[3] - a[1]), Math.max(sq(a[4] - a[0], a[5] - a[1]), sq(a[4] - a[2], a[5] - a[3])));
        return l == 0 ? 0 : Math.abs(cross) / l;
    }

    /**
     * The points {@code from} (id → {x, y}) carried by the affine map taking anchors {@code a} to
     * {@code b}: each point's barycentric coordinates in triangle a applied to triangle b.
     */
    static void carry(double[] a, double[] b, Map<Integer, double[]> from, Map<Integer, double[]> to) {
        double det = (a[2] - a[0]) * (a[5] - a[1]) - (a[4] - a[0]) * (a[3] - a[1]);
        if (det == 0) throw new IllegalArgumentException("the three anchors lie on one line");
        for (Map.Entry<Integer, double[]> e : from.entrySet()) {
            double px = e.getValue()[0] - a[0], py = e.getValue()[1] - a[1];
            double l1 = (px * (a[5] - a[1]) - py * (a[4] - a[0])) / det;
            double l2 = ((a[2] - a[0]) * py - (a[3] - a[1]) * px) / det;
            double l0 = 1 - l1 - l2;
            to.put(e.getKey(), new double[] {l0 * b[0] + l1 * b[2] + l2 * b[4], l0 * b[1] + l1 * b[3] + l2 * b[5]});
        }
    }

    private static double sq(double x, double y) { return x * x + y * y; }
}
