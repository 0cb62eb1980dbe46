package org.facefit.template;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.deform.LaplacianDeformer;
import org.facefit.deform.RegionOfInterest;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * The deformation half of the template feedback loop (FaceFit paper §4.4): the user changes a
 * fitted template's parameters, the contour vertices follow the curves and the surrounding region
 * follows them smoothly ({@link LaplacianDeformer}).
 *
 * <p>Calling order: 1. fit a template to the contour ({@link TemplateFitter}); 2.
 * {@link #precompute} once with the mesh, the fitted template, its contour vertices per curve and a
 * region of interest (this binds each contour vertex to a curve and a normalised parameter
 * u = t/L, and factors the deformation system); 3. for every new set of parameters (a drag step)
 * {@link #apply} (writes the mesh) or {@link #solve} (returns positions).
 *
 * <p>Displacement, not snapping: a contour vertex moves by C_new(u·L_new) − C_fit(u·L_fit), the
 * motion of its bound curve point, where u is the vertex's closest-point parameter on the FITTED
 * curve divided by L. So the vertex keeps its offset from the curve (real contours are not exact
 * parabolas), unchanged parameters leave the mesh exactly as it was, and the corners (u = ±1) stay
 * on the curves' ends when L changes. Every result is computed from the rest shape captured at
 * {@link #precompute}, so drag steps do not accumulate. A vertex listed under several curves (a
 * shared corner) is bound to the first. A closed mouth is applied as its {@link FeatureTemplate#expanded()}
 * open form (both middle curves equal), so the contour vertices of both middle curves follow the merged curve.
 */
public final class TemplateApplier {
    /** One contour vertex bound to a curve at normalised parameter u = t/L ∈ [−1, 1]. */
    public record Binding(int vertex, String curve, double u) {}

    private final Mesh mesh;
    private final RegionOfInterest region;
    private final List<Binding> bindings;
    private final List<String> curveNames;
    private final double[] rest;        // #H by 3 rest positions of the handles
    private final double[] fittedPoint; // #H by 3 curve points of the fitted template
    private final LaplacianDeformer deformer;
    private final double[] targets;

    private TemplateApplier(Mesh mesh, RegionOfInterest region, List<Binding> bindings, List<String> curveNames,
                            double[] rest, double[] fittedPoint, LaplacianDeformer deformer) {
        this.mesh = mesh;
        this.region = region;
        this.bindings = List.copyOf(bindings);
        this.curveNames = curveNames;
        this.rest = rest;
        this.fittedPoint = fittedPoint;
        this.deformer = deformer;
        this.targets = new double[rest.length];
    }

    /** {@link #precompute(Mesh, MeshTopology, FeatureTemplate, Map, RegionOfInterest, LaplacianDeformer.Weights)}
     *  with a geodesic region of {@code radius} around the contour and cotangent weights. */
    public static TemplateApplier precompute(Mesh mesh, FeatureTemplate fitted, Map<String, int[]> contour, double radius) {
        MeshTopology topo = MeshTopology.of(mesh);
        RegionOfInterest roi = RegionOfInterest.geodesic(mesh, topo, contourVertices(contour), radius);
        return precompute(mesh, topo, fitted, contour, roi, LaplacianDeformer.Weights.COTANGENT);
    }

    /** All distinct contour vertices, in curve order. */
    public static int[] contourVertices(Map<String, int[]> contour) {
        Set<Integer> s = new LinkedHashSet<>();
        for (int[] vs : contour.values()) for (int v : vs) s.add(v);
        return s.stream().mapToInt(Integer::intValue).toArray();
    }

    /**
     * Binds the contour vertices to the fitted template's curves and factors the deformation.
     *
     * @param contour curve name → vertex ids on it (names of {@code fitted.curveNames()})
     * @param region  must contain every contour vertex
     */
    public static TemplateApplier precompute(Mesh mesh, MeshTopology topo, FeatureTemplate fitted, Map<String, int[]> contour,
                                             RegionOfInterest region, LaplacianDeformer.Weights weights) {
        return precompute(mesh, topo, fitted, contour, region, new LaplacianDeformer(weights));
    }

    /**
     * As {@link #precompute(Mesh, MeshTopology, FeatureTemplate, Map, RegionOfInterest, LaplacianDeformer.Weights)}
     * with a configured (weights, energy, ordering) deformer, which this applier then owns and precomputes.
     */
    public static TemplateApplier precompute(Mesh mesh, MeshTopology topo, FeatureTemplate fitted, Map<String, int[]> contour,
                                             RegionOfInterest region, LaplacianDeformer deformer) {
        Objects.requireNonNull(mesh, "mesh");
        FeatureTemplate f = fitted.copy();
        double l = f.halfWidth();
        List<Binding> bindings = new ArrayList<>();
        Set<Integer> seen = new LinkedHashSet<>();
        double[] p = mesh.positions();
        for (Map.Entry<String, int[]> e : contour.entrySet()) {
            ParabolicCurve3D c = f.curve(e.getKey());
            for (int v : e.getValue()) {
                if (v < 0 || v >= mesh.vertexCount()) throw new IllegalArgumentException("contour vertex " + v
                        + " is not one of the mesh's " + mesh.vertexCount() + " vertices");
                if (!seen.add(v)) continue;
                double t = c.closestParameter(p[3 * v], p[3 * v + 1], p[3 * v + 2]);
                bindings.add(new Binding(v, e.getKey(), t / l));
            }
        }
        if (bindings.isEmpty()) throw new IllegalArgumentException("template applier needs at least one contour vertex");
        int nh = bindings.size();
        int[] handles = new int[nh];
        double[] rest = new double[3 * nh], fittedPoint = new double[3 * nh];
        for (int i = 0; i < nh; i++) {
            Binding b = bindings.get(i);
            handles[i] = b.vertex();
            System.arraycopy(p, 3 * b.vertex(), rest, 3 * i, 3);
            f.curve(b.curve()).point(b.u() * l, fittedPoint, 3 * i);
        }
        deformer.precompute(mesh, topo, region, handles);
        return new TemplateApplier(mesh, region, bindings, f.curveNames(), rest, fittedPoint, deformer);
    }

    public List<Binding> bindings() { return bindings; }
    public RegionOfInterest region() { return region; }
    public LaplacianDeformer deformer() { return deformer; }

    /** Target positions of the contour vertices (#H by 3, binding order) for the template's parameters. */
    public double[] handleTargets(FeatureTemplate template) {
        double[] out = new double[rest.length];
        handleTargets(template, out);
        return out;
    }

    private void handleTargets(FeatureTemplate given, double[] out) {
        FeatureTemplate template = given.expanded();
        if (!template.curveNames().equals(curveNames)) {
            throw new IllegalArgumentException("template has curves " + template.curveNames() + " but was precomputed with " + curveNames
                    + " (state changed?)");
        }
        double l = template.halfWidth();
        double[] q = new double[3];
        String last = null;
        ParabolicCurve3D c = null;
        for (int i = 0; i < bindings.size(); i++) {
            Binding b = bindings.get(i);
            if (!b.curve().equals(last)) { c = template.curve(b.curve()); last = b.curve(); }
            c.point(b.u() * l, q, 0);
            for (int k = 0; k < 3; k++) out[3 * i + k] = rest[3 * i + k] + q[k] - fittedPoint[3 * i + k];
        }
    }

    /** Moves the mesh for the template's parameters: writes its live positions and marks them changed. */
    public void apply(FeatureTemplate template) {
        handleTargets(template, targets);
        deformer.solveInto(targets, mesh.positions());
        mesh.markPositionsChanged();
    }

    /** The mesh's positions for the template's parameters, as a fresh #V by 3 array (the mesh is not touched). */
    public double[] solve(FeatureTemplate template) {
        handleTargets(template, targets);
        return deformer.solve(targets);
    }
}
