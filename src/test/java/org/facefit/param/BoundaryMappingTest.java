package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class BoundaryMappingTest {
    static final double TOL = 1e-12;

    @Test
    void convexHullOfASquareWithInnerPoints() {
        double[] pts = {0.5, 0.5, 0, 0, 1, 0, 0.2, 0.7, 1, 1, 0, 1, 0.5, 0};
        double[] h = BoundaryMapping.convexHull(pts);
        assertEquals(4, h.length / 2);
        assertEquals(1.0, BoundaryMapping.signedArea(h), TOL);
    }

    @Test
    void chordLengthOnAPolygonKeepsRelativeLengths() {
        // a loop of 4 equal 3D edges on the unit square: vertices land on the corners
        double[] p = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0};
        int[] loop = {0, 1, 2, 3};
        double[] corners = {0, 0, 1, 0, 1, 1, 0, 1};
        double[] uv = BoundaryMapping.toPolygon(p, loop, corners);
        for (int i = 0; i < 8; i++) assertEquals(corners[i], uv[i], TOL);
        double[] c = BoundaryMapping.toCircle(p, loop, 0, 0, 1);
        assertEquals(0, c[2], TOL);
        assertEquals(1, c[3], TOL);
    }
}
