package org.facefit.teach;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.HashMap;
import java.util.Map;
import java.util.Set;

import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mapping.ProjectTemplates;
import org.facefit.project.ProjectIO;
import org.facefit.template.TemplateFitter;

import org.facefit.correspond.Correspondence;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.param.MeshRegion;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;
import org.facefit.mesh.io.TextureFiles;

/**
 * Runs the mapping of the FaceFit paper §4.3–4.5 on a project with a {@link MappingSession} and
 * keeps every intermediate result as {@link TeachData}: feature points, contours interpolated by
 * arc length, the region flattened with mean value weights (Floater 2003) onto a circle, the
 * barycentric transfer of the flattened polygon to the texture polygon, the UVs and their quality,
 * the fitted templates and the user's drag (the project's template parameters against the fit) with
 * its remap, or a demo change of one parameter when nothing was dragged. The per-vertex explanations
 * (one-ring angles and weights, mean value coordinates w.r.t. the polygons) are recomputed here from
 * the formulas, independently of the library, and cross-checked against {@code param.MeanValueWeights}.
 *
 * <p>Headless: no AWT, no GL. Calling order: {@link #load(Project)} (reads mesh and image),
 * {@link #compute(Mesh, InterleavedU8, Project, int)} (or {@link #compute(Project)} for both).
 */
public final class TeachPipeline {
    /** Relative change of the demo remap stage's parameter (the lower lip's w: 1 doubles its bend). */
    public static final double DEFAULT_REMAP_FACTOR = 1.0;

    /**
     * A stored parameter counts as dragged when it differs from the fit by more than this (decimetres):
     * the project stores doubles exactly, so an undragged template compares equal up to the fit's
     * round-off, far below any drag (a pixel on the screen is about 1e-3 dm).
     */
    static final double DRAGGED_TOLERANCE = 1e-9;

    private TeachPipeline() { }

    /** Mesh and texture of a project. */
    public record Inputs(Mesh mesh, InterleavedU8 texture) {}

    /**
     * A copy of a project (through its file format), taken on the caller's thread so that a background
     * computation never sees later edits.
     */
    public static Project copyOf(Project p) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ProjectIO.write(p, out);
        return ProjectIO.read(new ByteArrayInputStream(out.toByteArray()), "project", p.baseDirectory());
    }

    /** Reads the project's mesh and texture (embedded or from files). */
    public static Inputs load(Project project) throws IOException {
        Mesh mesh = Project.EMBEDDED_HEAD.equals(project.meshSource())
                ? EmbeddedData.genericHead() : MeshIO.read(project.resolve(project.meshSource()));
        InterleavedU8 image;
        if (Project.EMBEDDED_PORTRAIT.equals(project.textureSource())) {
            try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
                image = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
            }
        } else {
            image = TextureFiles.read(project.resolve(project.textureSource()));
        }
        return new Inputs(mesh, image);
    }

    /** {@link #load} then {@link #compute(Mesh, InterleavedU8, Project, int)} with the default vertex. */
    public static TeachData compute(Project project) throws IOException {
        Inputs in = load(project);
        return compute(in.mesh(), in.texture(), project, -1);
    }

    /**
     * @param chosenVertex the vertex whose weights and transfer are shown; −1 picks an interior
     *                     vertex of the region near the centre of the flattened disc
     * @throws IllegalArgumentException if the project has no FACE_BORDER contour
     */
    public static TeachData compute(Mesh mesh, InterleavedU8 texture, Project project, int chosenVertex) {
        return compute(mesh, texture, project, chosenVertex, DEFAULT_REMAP_FACTOR);
    }

    /**
     * Runs a {@link MappingSession} on a copy of the mesh, then derives the per-vertex explanations.
     *
     * @param remapFactor when the project's templates are as fitted (nothing dragged), the demo remap stage
     *                    multiplies one mouth parameter by {@code 1 + remapFactor}
     */
    public static TeachData compute(Mesh mesh, InterleavedU8 texture, Project project, int chosenVertex, double remapFactor) {
        Mesh work = mesh.copy();
        MappingSession session = new MappingSession(project, work, texture.width, texture.height);
        session.precompute();
        session.solve();
        MappingSnapshot snap = session.snapshot();
        MappingQuality quality = session.faceQuality();
        double[] pos = work.positions().clone();

        Map<Integer, Correspondence> byId = new HashMap<>();
        for (Correspondence c : project.correspondences().all()) byId.put(c.id(), c);
        List<TeachData.Feature> features = new ArrayList<>();
        for (int k = 0; k < snap.featureIds().length; k++) {
            int v = snap.featureVertices()[k];
            Correspondence c = byId.get(snap.featureIds()[k]);
            features.add(new TeachData.Feature(snap.featureIds()[k], c == null || c.name() == null ? "" : c.name(), v,
                    pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], snap.featureTexturePx()[2 * k], snap.featureTexturePx()[2 * k + 1]));
        }
        List<TeachData.Contour> contours = new ArrayList<>();
        for (MappingSnapshot.Contour c : snap.contours()) {
            int[] vs = c.vertices();
            double[] s = new double[vs.length];
            for (int k = 1; k < vs.length; k++) s[k] = s[k - 1] + ChosenVertex.dist(pos, vs[k - 1], vs[k]);
            contours.add(new TeachData.Contour(c.name(), vs, s, c.texturePx(), c.featureIndex()));
        }
        int border = 0;
        String regionName = project.mapping().region().name();
        for (int c = 0; c < contours.size(); c++) if (contours.get(c).name().equals(regionName)) border = c;
        MeshRegion region = MeshRegion.of(work, snap.regionTriangles());
        // polygons of the barycentric transfer: the border and the contours inside the region (holes)
        List<int[]> loops = new ArrayList<>();
        List<double[]> texLoops = new ArrayList<>();
        for (int c = 0; c < contours.size(); c++) {
            TeachData.Contour tc = contours.get(c);
            if (c != border && !allIn(region, tc.vertices())) continue;
            if (c == border) { loops.add(0, tc.vertices()); texLoops.add(0, toUv(tc.texturePx(), texture)); }
            else { loops.add(tc.vertices()); texLoops.add(toUv(tc.texturePx(), texture)); }
        }
        double[] texPolygon = concat(texLoops);
        double[] flat = snap.flatUV();
        int v = chosenVertex >= 0 ? chosenVertex : centralVertex(region, loops, flat);
        TeachData.VertexWeights w = ChosenVertex.weightsOf(pos, region, v);
        TeachData.Transfer tr = ChosenVertex.transferOf(v, flat, loops, texPolygon);

        // (8) templates, (9) the user's drag (the project's template parameters) or a demo change, remapped
        List<TeachData.TemplateFit> fits = new ArrayList<>();
        TeachData.Remap remap = null;
        try {
            session.fitTemplates();
        } catch (IllegalArgumentException e) {
            // no template for this project's contours: stages 8 and 9 say so
        }
        MappingSnapshot fitted = session.snapshot();
        for (String name : session.templateNames()) {
            TemplateFitter.Result r = session.templateFit(name);
            fits.add(new TeachData.TemplateFit(name, session.templateParameterNames(name), session.templateParameters(name),
                    r.rmsDistance(), r.maxDistance(), fitted.templates().get(name)));
        }
        String target = session.templateNames().contains(MappingSession.MOUTH) ? MappingSession.MOUTH
                : session.templateNames().isEmpty() ? null : session.templateNames().get(0);
        if (target != null) remap = userDrag(session, work);
        if (target != null && remap == null) {
            List<String> names = session.templateParameterNames(target);
            double[] p = session.templateParameters(target);
            int pi = remapParameter(names, p);
            double before = p[pi];
            p[pi] = before * (1 + remapFactor);
            session.setTemplateParameters(target, p);
            session.endDrag();
            MappingSnapshot after = session.snapshot();
            remap = new TeachData.Remap(target, names.get(pi), before, p[pi], work.positions().clone(), after.uv(),
                    after.templates().get(target), session.faceQuality(), true,
                    List.of(new TeachData.Change(target, names.get(pi), before, p[pi])));
        }
        return new TeachData(pos, mesh.triangles().clone(), texture, List.copyOf(features), List.copyOf(contours),
                border, snap.regionTriangles(), region.vertices(), flat, snap.uv(), quality, w, tr, List.copyOf(fits), remap);
    }

    /**
     * The user's drag: the project's stored template settings ({@code templates.<name>}, written on
     * every template edit in the app) applied on top of the fit, as the editor does on opening. Null
     * when no template differs from its fit (then the stage falls back to the demo).
     */
    private static TeachData.Remap userDrag(MappingSession session, Mesh work) {
        ProjectTemplates.apply(session);
        List<TeachData.Change> changes = new ArrayList<>();
        TeachData.Change main = null;
        for (String name : session.templateNames()) {
            if (!session.isTemplateOpen(name)) {
                TeachData.Change c = new TeachData.Change(name, "open", 1, 0);
                changes.add(c);
                if (main == null) main = c;
            }
            List<String> names = session.templateParameterNames(name);
            double[] p = session.templateParameters(name), f = session.fittedTemplateParameters(name);
            for (int i = 0; i < p.length; i++) {
                if (Math.abs(p[i] - f[i]) <= DRAGGED_TOLERANCE) continue;
                TeachData.Change c = new TeachData.Change(name, names.get(i), f[i], p[i]);
                changes.add(c);
                boolean larger = main == null || Math.abs(c.after() - c.before()) > Math.abs(main.after() - main.before());
                if (larger || main.parameter().equals("open")) main = c;
            }
        }
        if (main == null) return null;
        MappingSnapshot after = session.snapshot();
        return new TeachData.Remap(main.template(), main.parameter(), main.before(), main.after(), work.positions().clone(), after.uv(),
                after.templates().get(main.template()), session.faceQuality(), false, List.copyOf(changes));
    }

    /**
     * The parameter the demo remap stage changes: the lower lip, i.e. the most negative {@code w_} (the
     * curve bending down; for a closed mouth that is middle2), else the {@code w_} of largest
     * magnitude, else the last parameter.
     */
    static int remapParameter(List<String> names, double[] values) {
        int best = -1;
        for (int i = 0; i < names.size(); i++) {
            if (!names.get(i).startsWith("w_")) continue;
            if (best < 0 || values[i] < values[best] || (values[best] >= 0 && Math.abs(values[i]) > Math.abs(values[best]))) best = i;
        }
        return best >= 0 ? best : names.size() - 1;
    }

    private static double[] toUv(double[] px, InterleavedU8 tex) {
        double[] uv = new double[px.length];
        for (int k = 0; k < px.length / 2; k++) {
            uv[2 * k] = px[2 * k] / tex.width;
            uv[2 * k + 1] = 1 - px[2 * k + 1] / tex.height;
        }
        return uv;
    }

    private static double[] concat(List<double[]> parts) {
        int n = 0;
        for (double[] p : parts) n += p.length;
        double[] out = new double[n];
        int at = 0;
        for (double[] p : parts) { System.arraycopy(p, 0, out, at, p.length); at += p.length; }
        return out;
    }

    /** The same data with another chosen vertex (must be {@link #isInterior}). */
    public static TeachData withVertex(TeachData d, int v) {
        if (!isInterior(d, v)) throw new IllegalArgumentException("vertex " + v + " is not an interior vertex of the region");
        Mesh mesh = Mesh.of(d.positions(), d.triangles());
        MeshRegion region = MeshRegion.of(mesh, d.regionTriangles());
        TeachData.Transfer old = d.transfer();
        List<int[]> loops = new ArrayList<>();
        int[] s = old.loopStarts();
        for (int l = 0; l + 1 < s.length; l++) loops.add(Arrays.copyOfRange(old.polygonVertices(), s[l], s[l + 1]));
        return new TeachData(d.positions(), d.triangles(), d.texture(), d.features(), d.contours(), d.borderIndex(),
                d.regionTriangles(), d.regionVertices(), d.flatUV(), d.uv(), d.quality(),
                ChosenVertex.weightsOf(d.positions(), region, v), ChosenVertex.transferOf(v, d.flatUV(), loops, old.texPolygon()),
                d.templates(), d.remap());
    }

    /** Whether vertex v is inside the region and on none of its boundary loops (so it has a full mean-value row). */
    public static boolean isInterior(TeachData d, int v) {
        if (Arrays.binarySearch(d.regionVertices(), v) < 0) return false;
        for (TeachData.Contour c : d.contours()) for (int u : c.vertices()) if (u == v) return false;
        return true;
    }

    private static double sq(double x) { return x * x; }

    private static boolean allIn(MeshRegion r, int[] vs) {
        for (int v : vs) if (!r.contains(v)) return false;
        return true;
    }

    private static int centralVertex(MeshRegion region, List<int[]> loops, double[] flat) {
        Set<Integer> onLoop = new HashSet<>();
        for (int[] l : loops) for (int v : l) onLoop.add(v);
        for (int[] l : region.boundaryLoops()) for (int v : l) onLoop.add(v);
        int best = -1;
        double bestD = Double.MAX_VALUE;
        for (int v : region.vertices()) {
            if (onLoop.contains(v)) continue;
            double d = sq(flat[2 * v] - 0.5) + sq(flat[2 * v + 1] - 0.5);
            if (d < bestD) { bestD = d; best = v; }
        }
        return best;
    }

    static Optional<TeachData.Contour> contour(TeachData d, String name) {
        return d.contours().stream().filter(c -> c.name().equals(name)).findFirst();
    }
}
