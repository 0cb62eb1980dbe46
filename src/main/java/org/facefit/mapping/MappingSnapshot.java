package org.facefit.mapping;

import java.util.List;
import java.util.Map;

/**
 * An immutable view of every stage of a {@link MappingSession}, for the teaching stepper and for
 * tests: arrays are copies, taken when {@link MappingSession#snapshot()} was called.
 *
 * @param featureVertices   #P mesh vertex ids of the correspondences that drive the mapping (control order)
 * @param featureIds        #P correspondence ids, same order
 * @param featureTexturePx  #P by 2 texture points in pixels (x right, y down)
 * @param contours          the feature contours, region border first
 * @param regionTriangles   mesh triangle ids of the face region (sorted)
 * @param flatPolygon       the flattened outer border, #B by 2 (the convex curve it is pinned to)
 * @param flatUV            #V by 2 flattened positions (valid on the region's vertices, 0 elsewhere)
 * @param uv                #V by 2 final UVs of the whole head (OBJ convention, v up)
 * @param templates         template name → its curves sampled by arc length, each #N by 3 (3D polylines)
 */
public record MappingSnapshot(int[] featureVertices, int[] featureIds, double[] featureTexturePx,
                              List<Contour> contours, int[] regionTriangles, double[] flatPolygon,
                              double[] flatUV, double[] uv, Map<String, List<double[]>> templates) {

    /**
     * One feature contour.
     *
     * @param name        contour name (FACE_BORDER, MOUTH_INNER, …)
     * @param vertices    #C mesh vertex chain (closed: the last joins the first)
     * @param points3d    #C by 3 positions of the chain
     * @param texturePx   #C by 2 texture contour points in pixels, interpolated by arc length (§4.3)
     * @param featureIndex #P indices into the chain of the feature points
     */
    public record Contour(String name, int[] vertices, double[] points3d, double[] texturePx, int[] featureIndex) {}

    /**
     * Mean value weights of one vertex (Floater 2003, Eq. 5), as used by the flattening.
     *
     * @param vertex     the vertex
     * @param neighbours its neighbours, increasing ids
     * @param lambda     normalised weights λ_ij, summing to 1
     */
    public record VertexWeights(int vertex, int[] neighbours, double[] lambda) {}
}
