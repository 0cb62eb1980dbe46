package org.facefit.cli;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.facefit.files.AtomicFiles;
import org.facefit.files.OutputFolder;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.UvOverlay;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.project.MappingOptions;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.project.TemplateSettings;
import org.facefit.quality.MappingQuality;
import org.facefit.texture.OpeningCaps;

/** {@code ./facefit map}: maps the project's texture onto its head, without and with templates (§4.3, §4.4). */
public final class MapCommand implements Command {
    @Override public String name() { return "map"; }

    /** The largest template parameter accepted, in head sizes (largest side of the bounding box). */
    static final double TEMPLATE_LIMIT_HEAD_SIZES = 10;

    @Override public String summary() { return "texture-map a project's photo onto its head (without and with templates), renders + metrics.json"; }

    @Override
    public String usage() {
        return """
                Usage: ./facefit map [options] --out DIR
                Maps the texture of a project onto its head (FaceFit paper §4.3: contours, flattening
                (mapping.parameterization), barycentric mapping; the rest of the head continuous; folds
                removed by a foldover-free untangling, feature points and contours kept) and again after the
                curve templates (§4.4) were adjusted to the photo. Writes into DIR:
                  head.obj/.mtl, texture.png   the textured head; texture.png is the rendering
                                     texture (the photo, outside the face filled: --fill-outside);
                                     caps behind the mouth and eyes show the photo inside them
                  head.glb                     glTF 2.0 binary: the head with texture.png embedded
                  head.ply                     binary PLY with the same UVs (texture: texture.png)
                  head-templates.obj/.mtl, texture-templates.png   the same with templates
                  head-templates.glb, head-templates.ply          (likewise)
                  segmentation.png             the photo, its background (HeadSegmentation) tinted magenta
                  photo.png                    the photo as mapped: one larger than the texture side
                                     (2048, or twice the larger --size) is reduced by a power of
                                     two and the texture points scaled with it (the UVs do not
                                     change; textureSize in metrics.json)
                  front.png side.png three-quarter.png                  renders without templates
                  templates-front.png templates-side.png templates-three-quarter.png   with templates
                  uv.png, uv-templates.png     the texture with the UV mesh drawn over it (red: flipped)
                  metrics.json                 feature error (px), flips, degenerate triangles,
                                               stretch L2/Linf, angle distortion (each for the
                                               wholeHead and the face region), stage timings, counts,
                                               fillOutside (mode, pixels filled, ms)
                Options:
                  --out DIR          output folder (created if missing; required)
                  --project FILE     a project (.facefit.json); default: the embedded default project
                  --photo FILE       no project: the default project's points suggested on this photo
                                     (face landmarks, docs/landmarks-suggest.md); no face: exit 3
                  --mesh FILE        with --photo: this head instead of the embedded one, its points
                                     found on its front render
                  --size WxH         render size in pixels (default 800x800)
                  --no-templates     skip the "with templates" mapping and renders
                  --no-untangle      keep the linear map (with its folded triangles)
                  --direct           use the direct variant (interior solved straight onto the texture
                                     contours) instead of the barycentric mapping
                  --template LIST    override template parameters, comma-separated NAME.PARAM=VALUE,
                                     e.g. mouth.L=0.3,left-eye.w_upper=0.07 (mesh units)
                  --parameterization NAME   override the project's mapping.parameterization: the
                                     flattening weights, mean-value (Floater 2003; the default),
                                     shape-preserving (Floater 1997, the paper's §4.3) or uniform (Tutte)
                  --interpolate-contours true|false   override mapping.interpolateContours: true =
                                     chain vertices between feature points placed on the texture
                                     segment by arc length (§4.3); false = only the feature points
                                     are constrained, chain vertices mapped like interior ones
                  --fill-outside auto|off   override mapping.fillOutside: auto (the default for a
                                     photo) = the pixels only the rest of the head uses that cannot
                                     show it (below the mouth: not skin or turned away from the
                                     camera; above: background) are filled smoothly from the usable
                                     ones around, the face's pixels unchanged; off = render the
                                     photo as it is (a scanner's 360-degree texture)
                Correspondences inside the face region on no contour (a nose tip, a chin point) are
                interior point constraints: they land on their texture points and the UVs around follow.
                Correspondences outside the region (ears, ...) are ignored and counted in metrics.json
                (ignoredCorrespondences). metrics.json records the options ("mapping") and the
                constraints ("interiorConstraints").
                With templates: the mouth and eye templates are fitted to the mesh contours, then set to
                the parameters read off the photo (each texture contour taken into its template's plane
                and scaled by the eye distance; see MappingSession.textureTemplateParameters), then to
                parameters stored in the project, then to --template; the head is deformed and remapped.
                Without OpenGL the renders are skipped (one line says so); OBJ and metrics are written.
                """;
    }

    @Override
    public int run(List<String> argv, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("out").option("project").option("photo").option("mesh").option("size").option("template")
                .option("parameterization").option("interpolate-contours").option("fill-outside")
                .flag("no-templates").flag("direct").flag("no-untangle").parse(argv);
        if (!a.positional().isEmpty()) throw new CliException("unexpected argument '" + a.positional().get(0) + "' (see ./facefit map --help)");
        Path outDir = Path.of(a.require("out"));
        int[] size = RenderCommand.size(a.get("size", "800x800"));
        Map<String, Map<String, Double>> overrides = overrides(a.get("template", ""));
        Project project;
        Suggested photo = null;
        try {
            project = a.has("project") ? ProjectIO.read(a.path("project")) : Project.defaultProject();
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 2);
        }
        if (a.has("photo")) {
            if (a.has("project")) throw new CliException("--photo and --project exclude each other (see ./facefit map --help)");
            photo = suggested(a.path("photo"), out, RenderCommand.textureSideFor(size));
            project = photo.project();
            if (a.has("mesh")) MeshSuggestion.place(project, a.path("mesh"), out);
        } else if (a.has("mesh")) {
            throw new CliException("--mesh needs --photo (see ./facefit map --help)");
        }
        project.setMapping(mappingOptions(project.mapping(), a));
        Mesh mesh = ProjectSources.loadMesh(project);
        for (Map.Entry<String, Map<String, Double>> t : overrides.entrySet()) {
            for (Map.Entry<String, Double> e : t.getValue().entrySet()) checkScale(t.getKey() + "." + e.getKey(), e.getValue(), mesh);
        }
        WorkingTexture working = photo != null ? photo.working() : WorkingTexture.load(project, RenderCommand.textureSideFor(size));
        InterleavedU8 texture = working.image();
        ObjectMapper json = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        ObjectNode metrics = json.createObjectNode();
        metrics.put("mesh", project.meshSource());
        metrics.put("texture", project.textureSource());
        metrics.putObject("textureSize").put("file", working.fileWidth() + "x" + working.fileHeight())
                .put("working", texture.width + "x" + texture.height);
        metrics.put("variant", a.has("direct") ? "direct" : "barycentric");
        metrics.put("vertices", mesh.vertexCount());
        metrics.put("triangles", mesh.triangleCount());
        metrics.put("correspondences", project.correspondences().size());
        MappingSession s = new MappingSession(project, mesh, texture.width, texture.height);
        if (a.has("direct")) s.variant(MappingSession.Variant.DIRECT);
        if (a.has("no-untangle")) s.untangle(false);
        try {
            s.solve();
        } catch (IllegalArgumentException e) {
            throw new CliException(a.get("project", "default project") + ": cannot map: " + e.getMessage(), 2);
        }
        metrics.put("regionTriangles", s.regionTriangleCount());
        metrics.put("controls", s.controlIds().length);
        MapMetrics.putMappingOptions(metrics, s);
        boolean gl = true;
        ObjectNode fill = metrics.putObject("fillOutside");
        fill.put("mode", project.mapping().fillOutside());
        OutputFolder folder;
        try {
            folder = OutputFolder.begin(outDir);
        } catch (IOException e) {
            throw new CliException("cannot create " + outDir + ": " + RenderCommand.describe(e), 1);
        }
        Path dir = folder.dir();
        try (folder) {
            ImageFiles.writePng(texture, dir.resolve("photo.png"));
            InterleavedU8 rendering = MapOutputs.renderingTexture(s, mesh, texture, fill.putObject("withoutTemplates"),
                    dir.resolve("segmentation.png"));
            ImageFiles.writePng(rendering, dir.resolve("texture.png"));
            OpeningCaps.Result caps = MapOutputs.capped(s, mesh, metrics.putObject("openingCaps"));
            MeshIO.writeObj(caps.mesh(), dir.resolve("head.obj"), "texture.png");
            MeshIO.writeGlb(caps.mesh(), rendering, dir.resolve("head.glb"));
            MeshIO.write(caps.mesh(), dir.resolve("head.ply"));
            metrics.set("withoutTemplates", MapMetrics.qualityJson(json, s));
            metrics.set("timingsMs", MapMetrics.timings(json, s));
            ImageFiles.writePng(UvOverlay.draw(texture, mesh.triangles(), s.uvs(), s.quality().triangleFlipped(), s.snapshot().featureTexturePx()), dir.resolve("uv.png"));
            gl = MapOutputs.renders(caps.mesh(), rendering, size, dir, "", err);
            if (!a.has("no-templates")) {
                s.fitTemplates();
                // a mouth the project stores closed (templates.mouth.open = false) is closed before its parameters apply
                for (String name : s.templateNames()) if (s.template(name).canClose() && project.template(name).map(t -> !t.open()).orElse(false)) s.setTemplateOpen(name, false);
                Map<String, double[]> target = s.textureTemplateParameters();
                ObjectNode tj = json.createObjectNode();
                for (String name : s.templateNames()) {
                    double[] p = target.get(name);
                    List<String> names = s.templateParameterNames(name);
                    TemplateSettings stored = project.template(name).orElse(null);
                    if (stored != null) for (Map.Entry<String, Double> e : stored.parameters().entrySet()) p[index(names, name, e.getKey())] = e.getValue();
                    Map<String, Double> o = overrides.remove(name);
                    if (o != null) for (Map.Entry<String, Double> e : o.entrySet()) p[index(names, name, e.getKey())] = e.getValue();
                    ObjectNode one = tj.putObject(name);
                    double[] fitted = s.fittedTemplateParameters(name);
                    for (int i = 0; i < names.size(); i++) {
                        one.putObject(names.get(i)).put("fitted", fitted[i]).put("applied", p[i]);
                    }
                    one.put("fitRmsDistance", s.templateFit(name).rmsDistance());
                    s.setTemplateParameters(name, p);
                }
                if (!overrides.isEmpty()) throw new CliException("--template: no template '" + overrides.keySet().iterator().next() + "' (templates: " + s.templateNames() + ")");
                s.endDrag();
                metrics.set("templates", tj);
                metrics.set("withTemplates", MapMetrics.qualityJson(json, s));
                metrics.set("templateTimingsMs", MapMetrics.timings(json, s));
                InterleavedU8 renderingT = MapOutputs.renderingTexture(s, mesh, texture, fill.putObject("withTemplates"));
                ImageFiles.writePng(renderingT, dir.resolve("texture-templates.png"));
                Mesh cappedT = MapOutputs.capped(s, mesh, metrics.putObject("openingCapsWithTemplates")).mesh();
                MeshIO.writeObj(cappedT, dir.resolve("head-templates.obj"), "texture-templates.png");
                MeshIO.writeGlb(cappedT, renderingT, dir.resolve("head-templates.glb"));
                MeshIO.write(cappedT, dir.resolve("head-templates.ply"));
                ImageFiles.writePng(UvOverlay.draw(texture, mesh.triangles(), s.uvs(), s.quality().triangleFlipped(), s.snapshot().featureTexturePx()), dir.resolve("uv-templates.png"));
                if (gl) MapOutputs.renders(cappedT, renderingT, size, dir, "templates-", err);
            }
            metrics.put("rendered", gl);
            AtomicFiles.write(dir.resolve("metrics.json"), json.writeValueAsBytes(metrics), true);
            folder.commit();
        } catch (IOException e) {
            throw new CliException("cannot write into " + outDir + ": " + RenderCommand.describe(e), 1);
        }
        MappingQuality q = s.quality();
        out.println("mapped " + mesh.vertexCount() + " vertices into " + outDir);
        out.println("  whole head:  " + q.summary());
        out.println("  face region: " + s.faceQuality().summary());
        return 0;
    }

    /** The project {@code --photo} suggests and its photo reduced to the working size. */
    private record Suggested(Project project, WorkingTexture working) {
    }

    /** Suggests the points on the photo decoded at the working size (its summary printed). */
    private static Suggested suggested(Path photo, PrintStream out, int maxSide) throws CliException {
        PhotoSuggestion ps = PhotoSuggestion.of(photo, maxSide).requireFace();
        out.println(ps.summary());
        Project p = ps.project();
        return new Suggested(p, WorkingTexture.of(p, new ImageFiles.Fitted(ps.image(), ps.fileWidth(), ps.fileHeight())));
    }


    /** The project's mapping options with --parameterization / --interpolate-contours applied. */
    static MappingOptions mappingOptions(MappingOptions mo, Args a) throws CliException {
        String param = a.get("parameterization", mo.parameterization());
        if (!MappingOptions.PARAMETERIZATIONS.contains(param)) {
            throw new CliException("--parameterization: unknown '" + param + "' (known: " + String.join(", ", MappingOptions.PARAMETERIZATIONS) + ")");
        }
        boolean interp = mo.interpolateContours();
        if (a.has("interpolate-contours")) {
            String v = a.get("interpolate-contours", "");
            if (!v.equals("true") && !v.equals("false")) throw new CliException("--interpolate-contours: expected true or false, got '" + v + "'");
            interp = v.equals("true");
        }
        String fill = a.get("fill-outside", mo.fillOutside());
        if (!MappingOptions.FILL_OUTSIDE_VALUES.contains(fill)) {
            throw new CliException("--fill-outside: expected " + String.join(" or ", MappingOptions.FILL_OUTSIDE_VALUES) + ", got '" + fill + "'");
        }
        return new MappingOptions(param, mo.region(), interp, fill);
    }

    private static int index(List<String> names, String template, String param) throws CliException {
        int i = names.indexOf(param);
        if (i < 0) throw new CliException("template " + template + " has no parameter '" + param + "' (it has " + names + ")");
        return i;
    }

    /** Template parameters are lengths on the head (Eq. 2): one beyond ten head sizes is a typing error, not a face. */
    static void checkScale(String what, double v, Mesh mesh) throws CliException {
        Bounds b = Bounds.of(mesh);
        double size = Math.max(b.sizeX(), Math.max(b.sizeY(), b.sizeZ()));
        if (Math.abs(v) > TEMPLATE_LIMIT_HEAD_SIZES * size) {
            throw new CliException("--template: " + what + "=" + v + " is more than " + (int) TEMPLATE_LIMIT_HEAD_SIZES
                    + " times the head's size (" + String.format(Locale.ROOT, "%.4g", size) + ")");
        }
    }

    static Map<String, Map<String, Double>> overrides(String list) throws CliException {
        Map<String, Map<String, Double>> out = new LinkedHashMap<>();
        if (list.isBlank()) return out;
        for (String item : list.split(",")) {
            String t = item.trim();
            int dot = t.indexOf('.'), eq = t.indexOf('=');
            if (dot <= 0 || eq < dot + 2) throw new CliException("--template: expected NAME.PARAM=VALUE, got '" + t + "'");
            double v;
            try {
                v = Double.parseDouble(t.substring(eq + 1).trim());
            } catch (NumberFormatException e) {
                throw new CliException("--template: '" + t.substring(eq + 1).trim() + "' is not a number (in '" + t + "')");
            }
            if (!Double.isFinite(v)) throw new CliException("--template: value must be finite, got '" + t + "'");
            out.computeIfAbsent(t.substring(0, dot), k -> new LinkedHashMap<>()).put(t.substring(dot + 1, eq).trim(), v);
        }
        return out;
    }
}
