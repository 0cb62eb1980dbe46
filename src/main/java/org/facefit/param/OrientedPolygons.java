package org.facefit.param;

import java.util.Arrays;
import java.util.List;

/**
 * The boundary polygons of {@link BarycentricMapper} in the flat domain, loops oriented so the domain lies
 * to their left (Hormann and Floater 2006, signed angles): the outer one (largest area) counter-clockwise,
 * the holes clockwise. Each polygon vertex keeps its row in the texture polygon (loop after loop).
 *
 * @param polyVertex   per loop, its mesh vertices in the oriented order
 * @param polyRow      per loop, the texture-polygon row of each of its vertices, in the same order
 * @param polygonRowOf per mesh vertex, its texture-polygon row, or -1 off the polygons
 * @param total        the number of polygon vertices
 */
record OrientedPolygons(int[][] polyVertex, int[][] polyRow, int[] polygonRowOf, int total) {
    /**
     * @param flatUV         #V by 2 flattened positions
     * @param polygons       the loops (vertex ids), numbered loop after loop as the texture polygon's rows
     * @param regionVertices sorted; every polygon vertex must be one
     * @param nv             the mesh's vertex count
     */
    static OrientedPolygons of(double[] flatUV, List<int[]> polygons, int[] regionVertices, int nv) {
        int total = 0;
        for (int[] p : polygons) total += p.length;
        double[][] poly = new double[polygons.size()][];
        int[][] polyRow = new int[polygons.size()][];
        int[][] polyVertex = new int[polygons.size()][];
        int[] polygonRowOf = new int[nv];
        Arrays.fill(polygonRowOf, -1);
        int base = 0, outer = 0;
        double outerArea = -1;
        for (int l = 0; l < polygons.size(); l++) {
            int[] loop = polygons.get(l);
            poly[l] = new double[2 * loop.length];
            polyRow[l] = new int[loop.length];
            polyVertex[l] = loop.clone();
            for (int k = 0; k < loop.length; k++) {
                if (Arrays.binarySearch(regionVertices, loop[k]) < 0) throw new IllegalArgumentException("polygon vertex " + loop[k]
                        + " is not in the region");
                poly[l][2 * k] = flatUV[2 * loop[k]];
                poly[l][2 * k + 1] = flatUV[2 * loop[k] + 1];
                polyRow[l][k] = base + k;
                polygonRowOf[loop[k]] = base + k;
            }
            base += loop.length;
            double area = Math.abs(BoundaryMapping.signedArea(poly[l]));
            if (area > outerArea) { outerArea = area; outer = l; }
        }
        for (int l = 0; l < poly.length; l++) {
            double area = BoundaryMapping.signedArea(poly[l]);
            if ((l == outer) != (area > 0)) { reverse(poly[l]); reverseInts(polyRow[l]); reverseInts(polyVertex[l]); }
        }
        return new OrientedPolygons(polyVertex, polyRow, polygonRowOf, total);
    }

    private static void reverse(double[] p) {
        int n = p.length / 2;
        for (int i = 0, j = n - 1; i < j; i++, j--) {
            double x = p[2 * i], y = p[2 * i + 1];
            p[2 * i] = p[2 * j]; p[2 * i + 1] = p[2 * j + 1];
            p[2 * j] = x; p[2 * j + 1] = y;
        }
    }

    private static void reverseInts(int[] a) {
        for (int i = 0, j = a.length - 1; i < j; i++, j--) { int t = a[i]; a[i] = a[j]; a[j] = t; }
    }
}
