package org.facefit.ui.teach;

import java.awt.Rectangle;
import java.awt.geom.Point2D;

/**
 * An affine map from a data rectangle onto a screen rectangle, uniform scale, centred; y up in the
 * data when {@code flipY} (flattened domain, mesh front view), y down otherwise (texture pixels).
 */
final class View2D {
    final double scale, ox, oy;
    final boolean flipY;
    final Rectangle screen;

    View2D(double minX, double minY, double maxX, double maxY, Rectangle screen, boolean flipY, double margin) {
        this.screen = screen;
        this.flipY = flipY;
        double w = Math.max(1e-12, maxX - minX), h = Math.max(1e-12, maxY - minY);
        double sw = screen.width - 2 * margin, sh = screen.height - 2 * margin;
        scale = Math.min(sw / w, sh / h);
        double cx = (minX + maxX) / 2, cy = (minY + maxY) / 2;
        ox = screen.x + screen.width / 2.0 - cx * scale;
        oy = flipY ? screen.y + screen.height / 2.0 + cy * scale : screen.y + screen.height / 2.0 - cy * scale;
    }

    /** Fits the bounding box of the #N by 2 points (stride {@code stride}, offset {@code off}). */
    static View2D fit(double[] pts, int stride, Rectangle screen, boolean flipY, double margin) {
        double minX = Double.MAX_VALUE, minY = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        for (int i = 0; i + 1 < pts.length; i += stride) {
            minX = Math.min(minX, pts[i]); maxX = Math.max(maxX, pts[i]);
            minY = Math.min(minY, pts[i + 1]); maxY = Math.max(maxY, pts[i + 1]);
        }
        return new View2D(minX, minY, maxX, maxY, screen, flipY, margin);
    }

    double sx(double x) { return ox + x * scale; }
    double sy(double y) { return flipY ? oy - y * scale : oy + y * scale; }

    /** Screen point back to data coordinates. */
    Point2D.Double inverse(double px, double py) {
        return new Point2D.Double((px - ox) / scale, flipY ? (oy - py) / scale : (py - oy) / scale);
    }
}
