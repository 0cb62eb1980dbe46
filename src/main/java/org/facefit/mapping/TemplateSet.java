package org.facefit.mapping;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.facefit.correspond.ContourPath;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.curve.CurveFrame;
import org.facefit.curve.ParabolicCurve3D;
import org.facefit.deform.LaplacianDeformer;
import org.facefit.deform.RegionOfInterest;
import org.facefit.mapping.MappingSession.Stage;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.project.Project;
import org.facefit.template.EyeTemplate;
import org.facefit.template.FeatureTemplate;
import org.facefit.template.MouthTemplate;
import org.facefit.template.TemplateApplier;
import org.facefit.template.TemplateFitter;
import org.joml.Vector3d;

/**
 * The feature templates of a session (FaceFit paper §4.4), by name: a {@link MouthTemplate} fitted
 * to the mouth opening (MOUTH_INNER: the middle curves) and the lips' outline (MOUTH_OUTER, when the
 * project has one: upper1, upper2 and lower), and an {@link EyeTemplate} to each eye contour, each with the precomputed
 * Laplacian deformation of a geodesic region around its contour ({@link TemplateSlot}). Fitting
 * reads the mesh and does not move it; the drag ({@link TemplateDrag}) changes the live parameters.
 */
final class TemplateSet {
    private static final Vector3d UP = new Vector3d(0, 1, 0), OUT = new Vector3d(0, 0, 1);

    private final Mesh mesh;
    private final MeshTopology topo;
    private final Map<String, TemplateSlot> slots = new LinkedHashMap<>();

    TemplateSet(Mesh mesh, MeshTopology topo) {
        this.mesh = mesh;
        this.topo = topo;
    }

    /**
     * Fits the templates to the layout's contours (mouth: corners = correspondences named ch_r/ch_l,
     * eyes: en_/ex_, else the contour's extreme vertices in x) from the current shape, replacing any
     * fitted before, and precomputes their deformations ({@code radius}·L around each contour).
     */
    void fit(FaceLayout layout, Project project, double radius, StageClock clock) {
        long t0 = System.nanoTime();
        slots.clear();
        for (MappedContour cd : layout.contours) {
            switch (cd.contour().name()) {
                case MOUTH_INNER -> fit(layout, project, radius, MappingSession.MOUTH, new MouthTemplate(CurveFrame.IDENTITY, 1), cd,
                        "ch_r", "ch_l", MouthTemplate.MIDDLE1, MouthTemplate.MIDDLE2);
                case LEFT_EYE -> fit(layout, project, radius, MappingSession.LEFT_EYE, new EyeTemplate(CurveFrame.IDENTITY, 1),
                        cd, "en_l", "ex_l", EyeTemplate.UPPER, EyeTemplate.LOWER);
                case RIGHT_EYE -> fit(layout, project, radius, MappingSession.RIGHT_EYE, new EyeTemplate(CurveFrame.IDENTITY, 1),
                        cd, "ex_r", "en_r", EyeTemplate.UPPER, EyeTemplate.LOWER);
                default -> { }
            }
        }
        clock.timeSince(Stage.FIT_TEMPLATES, t0);
        clock.fire(Stage.FIT_TEMPLATES);
    }

    private void fit(FaceLayout layout, Project project, double radius, String name, FeatureTemplate t, MappedContour cd,
            String cornerA, String cornerB, String upperCurve, String lowerCurve) {
        int[] loop = cd.path().vertices();
        int a = namedVertex(project, cd, cornerA), b = namedVertex(project, cd, cornerB);
        if (a < 0 || b < 0 || a == b) {
            a = loop[0];
            b = loop[0];
            for (int v : loop) {
                if (mesh.x(v) < mesh.x(a)) a = v;
                if (mesh.x(v) > mesh.x(b)) b = v;
            }
        }
        if (mesh.x(a) > mesh.x(b)) { // x along the head's +x
            int s = a;
            a = b;
            b = s;
        }
        TemplateFitter.Halves h = TemplateFitter.splitClosedContour(mesh, loop, a, b, UP);
        Map<String, int[]> contour = new LinkedHashMap<>();
        contour.put(upperCurve, h.upper());
        contour.put(lowerCurve, h.lower());
        if (t instanceof MouthTemplate) contour.putAll(lipsOutline(project, a, b));
        Map<String, double[]> pts = new LinkedHashMap<>();
        contour.forEach((k, v) -> pts.put(k, TemplateFitter.points(mesh, v)));
        TemplateFitter.Result r = new TemplateFitter().fit(t, pts, point(a), point(b), OUT);
        RegionOfInterest roi = RegionOfInterest.geodesic(mesh, topo, TemplateApplier.contourVertices(contour),
                radius * t.halfWidth());
        TemplateApplier ap = TemplateApplier.precompute(mesh, topo, t, contour, roi, LaplacianDeformer.Weights.COTANGENT);
        boolean inside = true;
        boolean[] onBorder = new boolean[mesh.vertexCount()];
        for (int v : layout.outer) onBorder[v] = true;
        for (int v : roi.vertices()) inside &= layout.region.contains(v) && !onBorder[v];
        slots.put(name, new TemplateSlot(t, contour, ap, r, new int[] {a, b}, inside));
    }

    /**
     * The upper1, upper2 and lower curves' vertices on the project's {@code MOUTH_OUTER} contour (the
     * lips' outline, §4.4 Fig. 6): its mesh path split at the vertices nearest the mouth corners
     * {@code a} and {@code b}, the upper half split again at the philtrum
     * ({@link TemplateFitter#splitAtPhiltrum}). Empty without such a contour.
     */
    private Map<String, int[]> lipsOutline(Project project, int a, int b) {
        Map<String, int[]> out = new LinkedHashMap<>();
        FeatureContour fc = project.contour(FeatureContour.Name.MOUTH_OUTER).orElse(null);
        if (fc == null || !fc.closed()) return out;
        int[] loop;
        try {
            loop = ContourPath.of(mesh, topo, fc, project.correspondences()).vertices();
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("contour MOUTH_OUTER: " + e.getMessage(), e);
        }
        int oa = nearestOnLoop(loop, a), ob = nearestOnLoop(loop, b);
        if (oa == ob) throw new IllegalArgumentException("contour MOUTH_OUTER: both mouth corners are nearest its vertex " + oa);
        TemplateFitter.Halves h = TemplateFitter.splitClosedContour(mesh, loop, oa, ob, UP);
        TemplateFitter.Philtrum p = TemplateFitter.splitAtPhiltrum(mesh, h.upper(), UP);
        out.put(MouthTemplate.UPPER1, p.upper1());
        out.put(MouthTemplate.UPPER2, p.upper2());
        out.put(MouthTemplate.LOWER, h.lower());
        return out;
    }

    private int nearestOnLoop(int[] loop, int v) {
        int best = loop[0];
        double bd = Double.POSITIVE_INFINITY;
        for (int u : loop) {
            double d = Math.pow(mesh.x(u) - mesh.x(v), 2) + Math.pow(mesh.y(u) - mesh.y(v), 2) + Math.pow(mesh.z(u) - mesh.z(v), 2);
            if (d < bd) { bd = d; best = u; }
        }
        return best;
    }

    private int namedVertex(Project project, MappedContour cd, String name) {
        for (int id : cd.contour().ids()) {
            Correspondence c = project.correspondences().byId(id);
            if (name.equals(c.name())) return c.mesh().nearestVertex(mesh);
        }
        return -1;
    }

    private double[] point(int v) { return new double[] {mesh.x(v), mesh.y(v), mesh.z(v)}; }

    boolean isEmpty() { return slots.isEmpty(); }

    boolean has(String name) { return slots.containsKey(name); }

    List<String> names() { return List.copyOf(slots.keySet()); }

    /** The slots in fitting order (mouth, left eye, right eye). */
    Map<String, TemplateSlot> slots() { return Collections.unmodifiableMap(slots); }

    TemplateSlot slot(String name) {
        TemplateSlot s = slots.get(name);
        if (s == null) throw new IllegalArgumentException("no template '" + name + "' (fitted: " + slots.keySet() + ")");
        return s;
    }

    /** The fitted parameters in the template's current open/closed state (closed: middle curves merged at their mean). */
    double[] fittedParameters(String name) {
        TemplateSlot s = slot(name);
        if (s.live.isOpen()) return s.fitted.clone();
        FeatureTemplate t = s.live.copy();
        t.setOpen(true);
        t.setParameters(s.fitted);
        t.setOpen(false);
        return t.parameters();
    }

    /**
     * Whether opening ({@code open}) or closing a template changes its state.
     *
     * @throws IllegalArgumentException for a template that cannot be closed (an eye)
     */
    boolean needsSwitch(String name, boolean open) {
        TemplateSlot s = slot(name);
        if (!s.live.canClose()) {
            throw new IllegalArgumentException("template '" + name + "' cannot be opened or closed (only the mouth)");
        }
        return open != s.live.isOpen();
    }

    /**
     * The open template's parameters for the shape of its closed state: middle curves 1 and 2 merged
     * at their mean (w_middle = (w_middle1 + w_middle2)/2, likewise h), expanded back to five curves.
     */
    double[] mergedShape(String name) {
        FeatureTemplate merged = slot(name).live.copy();
        merged.setOpen(false);
        return merged.expanded().parameters();
    }

    /** Checks a parameter vector for a template: its length and finite values. */
    void checkParameters(String name, double[] params) {
        TemplateSlot s = slot(name);
        List<String> names = s.live.parameterNames();
        if (params.length != names.size()) {
            throw new IllegalArgumentException(name + " has " + names.size() + " parameters " + names + ", got " + params.length);
        }
        for (double p : params) if (!Double.isFinite(p)) throw new IllegalArgumentException(name + ": parameters must be finite");
    }

    /** The undoable state: every template's parameters. */
    TemplateState state() {
        Map<String, double[]> m = new LinkedHashMap<>();
        slots.forEach((k, s) -> m.put(k, s.live.parameters()));
        return new TemplateState(m);
    }

    /** Each template's curves sampled at {@code samples} points by arc length (3 per point), by name. */
    Map<String, List<double[]>> sampledCurves(int samples) {
        Map<String, List<double[]>> tp = new LinkedHashMap<>();
        slots.forEach((k, s) -> {
            List<double[]> curves = new ArrayList<>();
            for (ParabolicCurve3D c : s.live.curves()) curves.add(c.sampleByArcLength(samples));
            tp.put(k, Collections.unmodifiableList(curves));
        });
        return Collections.unmodifiableMap(tp);
    }
}
