package org.facefit.teach;

import java.util.List;

import boofcv.struct.image.InterleavedU8;
import org.facefit.quality.MappingQuality;

/**
 * Everything the teaching stepper shows, computed once from a project by {@link TeachPipeline}:
 * immutable by convention (arrays are never handed out for writing; exporters only read them).
 *
 * @param positions        #V by 3 mesh positions
 * @param triangles        #F by 3 mesh triangles
 * @param texture          the texture image (pixels, y down)
 * @param features         the correspondences that drive the mapping
 * @param contours         the feature contours, in project order
 * @param borderIndex      index in {@code contours} of the region border (FACE_BORDER)
 * @param regionTriangles  mesh triangle ids of the flattened region (sorted)
 * @param regionVertices   mesh vertex ids of the region (sorted)
 * @param flatUV           #V by 2 flattened positions (valid on the region's vertices)
 * @param uv               #V by 2 final UVs (v up), the region mapped, the rest of the head extended
 * @param quality          quality of the mapping over the region's triangles
 * @param weights          mean-value weights of the chosen vertex
 * @param transfer         barycentric transfer of the chosen vertex
 * @param templates        fitted templates (§4.4), possibly empty
 * @param remap            the user's template drag (or a demo change) and the remapped texture (§4.5), or null without templates
 */
public record TeachData(double[] positions, int[] triangles, InterleavedU8 texture, List<Feature> features,
                        List<Contour> contours, int borderIndex, int[] regionTriangles, int[] regionVertices,
                        double[] flatUV, double[] uv, MappingQuality quality,
                        VertexWeights weights, Transfer transfer, List<TemplateFit> templates, Remap remap) {

    /**
     * A fitted template.
     *
     * @param name       mouth, left-eye, right-eye
     * @param parameters parameter names (L, w_curve, h_curve, …)
     * @param values     fitted values, same order
     * @param rms        RMS distance of the contour from the template (mesh units)
     * @param max        largest such distance
     * @param curves     the template's curves sampled by arc length, each #N by 3
     */
    public record TemplateFit(String name, List<String> parameters, double[] values, double rms, double max, List<double[]> curves) {}

    /**
     * The drag-and-remap stage: the user's own drag (the project's template parameters against the
     * fitted ones) or, when nothing was dragged, a demo that changes one parameter by a fixed amount.
     *
     * @param template       the template shown (the one with the largest change)
     * @param parameter      its most changed parameter ({@code open} when the only change is closing the mouth)
     * @param before         that parameter's fitted value
     * @param after          its value in the project (user) or the demo's value
     * @param positionsAfter #V by 3 deformed positions
     * @param uvAfter        #V by 2 UVs after the remap
     * @param curvesAfter    the template's curves after the change
     * @param qualityAfter   quality of the remapped face
     * @param demo           true: nothing was dragged in the project, this is the fixed demo change
     * @param changes        every changed parameter of every template (for a closed mouth: {@code open} 1 → 0,
     *                       then its closed-form parameters against the fit merged the same way)
     */
    public record Remap(String template, String parameter, double before, double after, double[] positionsAfter,
                        double[] uvAfter, List<double[]> curvesAfter, MappingQuality qualityAfter,
                        boolean demo, List<Change> changes) {}

    /** One changed template parameter: fitted value before, value after. */
    public record Change(String template, String parameter, double before, double after) {}


    /** A feature point: correspondence id and name, its mesh vertex (3D) and texture point (px). */
    public record Feature(int id, String name, int vertex, double x, double y, double z, double texX, double texY) {}

    /**
     * A feature contour.
     *
     * @param name         FACE_BORDER, MOUTH_INNER, …
     * @param vertices     #C mesh vertex chain (closed)
     * @param arcLength    #C cumulative 3D arc length at each chain vertex (0 at the first)
     * @param texturePx    #C by 2 texture contour points in pixels, interpolated by arc length (§4.3)
     * @param featureIndex indices into the chain of the feature points
     */
    public record Contour(String name, int[] vertices, double[] arcLength, double[] texturePx, int[] featureIndex) {
        public int size() { return vertices.length; }
    }

    /**
     * Mean value weights of one interior vertex (Floater 2003, Eq. 5.1):
     * {@code w_ij = (tan(α_{j−1}/2) + tan(α_j/2)) / ‖v_j − v_i‖}, {@code λ_ij = w_ij / Σ_k w_ik}.
     *
     * @param vertex     the vertex i
     * @param ring       its one-ring neighbours j, in fan order
     * @param angles     α_j: 3D angle at i between ring[j] and ring[j+1] (radians)
     * @param lengths    ‖v_j − v_i‖ in 3D
     * @param w          unnormalised weights
     * @param lambda     normalised weights, summing to 1
     */
    public record VertexWeights(int vertex, int[] ring, double[] angles, double[] lengths, double[] w, double[] lambda) {}

    /**
     * The barycentric transfer of one vertex (§4.3): its mean value coordinates μ_p with respect to
     * the flattened polygon(s) applied to the texture polygon.
     *
     * @param vertex       the vertex
     * @param flatPoint    its flattened position (x, y)
     * @param flatPolygon  #P by 2 flattened polygon vertices (all loops, loop after loop)
     * @param texPolygon   #P by 2 texture polygon vertices (UV, v up)
     * @param polygonVertices #P mesh vertex ids of the polygon vertices
     * @param loopStarts   index of the first vertex of each loop, plus #P at the end
     * @param mu           #P mean value coordinates of the vertex w.r.t. the flattened polygon(s)
     * @param uv           Σ_p μ_p · texPolygon_p (the vertex's texture coordinate)
     */
    public record Transfer(int vertex, double[] flatPoint, double[] flatPolygon, double[] texPolygon,
                           int[] polygonVertices, int[] loopStarts, double[] mu, double[] uv) {
        public int polygonSize() { return mu.length; }
    }

    public int vertexCount() { return positions.length / 3; }

    public Contour border() { return contours.get(borderIndex); }
}
