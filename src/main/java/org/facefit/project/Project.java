package org.facefit.project;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.TreeMap;
import org.facefit.correspond.Correspondences;
import org.facefit.craft.CraftState;
import org.facefit.correspond.FeatureContour;
import org.facefit.data.EmbeddedData;

/**
 * The FaceFit document: which mesh and texture, the correspondences between them, the feature
 * contours, the template parameters, the mapping options, the crafted face (paper 001, §3) and its painting (§4). Saved as JSON by {@link ProjectIO}
 * (format: docs/project-format.md).
 *
 * <p>Sources are strings: {@value #EMBEDDED_HEAD} / {@value #EMBEDDED_PORTRAIT} for the data in the
 * jar, otherwise a file path, relative paths resolving against the project file's folder
 * ({@link #resolve(String)}).
 */
public final class Project {
    public static final String EMBEDDED_HEAD = "embedded:generic-head";
    public static final String EMBEDDED_PORTRAIT = "embedded:portrait";
    /** Resource of the embedded default project. */
    public static final String DEFAULT_PROJECT_RESOURCE = "/org/facefit/data/default-project.json";

    private String meshSource;
    private String textureSource;
    private final Correspondences correspondences = new Correspondences();
    private final EnumMap<FeatureContour.Name, FeatureContour> contours = new EnumMap<>(FeatureContour.Name.class);
    private final TreeMap<String, TemplateSettings> templates = new TreeMap<>();
    private MappingOptions mapping = MappingOptions.defaults();
    private Path baseDirectory;
    private CraftState craft;
    private ProjectPainting painting;

    /** An empty project on the given sources. */
    public Project(String meshSource, String textureSource) {
        setMeshSource(meshSource);
        setTextureSource(textureSource);
    }

    /** The embedded head, the embedded portrait and no correspondences. */
    public static Project empty() {
        return new Project(EMBEDDED_HEAD, EMBEDDED_PORTRAIT);
    }

    /**
     * The embedded default project: the generic head and the portrait with correspondences on the
     * mouth, both eyes and the face border (a fresh copy each call).
     */
    public static Project defaultProject() {
        try (InputStream in = EmbeddedData.open(DEFAULT_PROJECT_RESOURCE)) {
            return ProjectIO.read(in, "embedded default project", null);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    public String meshSource() { return meshSource; }
    public String textureSource() { return textureSource; }
    public void setMeshSource(String s) { meshSource = requireSource(s, "mesh source"); }
    public void setTextureSource(String s) { textureSource = requireSource(s, "texture source"); }

    private static String requireSource(String s, String what) {
        Objects.requireNonNull(s, what);
        if (s.isBlank()) throw new IllegalArgumentException(what + " is empty");
        return s;
    }

    /** Whether a source names data in the jar ({@code embedded:…}). */
    public static boolean isEmbedded(String source) {
        return source.startsWith("embedded:");
    }

    /** The folder relative sources resolve against (the project file's folder), or null. */
    public Path baseDirectory() { return baseDirectory; }
    public void setBaseDirectory(Path dir) { baseDirectory = dir; }

    /**
     * The file a non-embedded source names: absolute as written, relative against
     * {@link #baseDirectory()} (or the working directory when there is none). Null for an embedded source.
     */
    public Path resolve(String source) {
        if (isEmbedded(source)) return null;
        Path p = Path.of(source);
        if (p.isAbsolute() || baseDirectory == null) return p;
        return baseDirectory.resolve(p).normalize();
    }

    public Correspondences correspondences() { return correspondences; }

    public Optional<FeatureContour> contour(FeatureContour.Name name) { return Optional.ofNullable(contours.get(name)); }
    /** All contours, in the order of {@link FeatureContour.Name}. */
    public List<FeatureContour> contours() { return List.copyOf(contours.values()); }
    /** Sets (replaces) the contour of that name. */
    public void setContour(FeatureContour c) { contours.put(c.name(), c); }
    public void removeContour(FeatureContour.Name name) { contours.remove(name); }

    /** Template settings by template name ("mouth", "left-eye", …), sorted by name. */
    public Map<String, TemplateSettings> templates() { return Collections.unmodifiableMap(templates); }
    public Optional<TemplateSettings> template(String name) { return Optional.ofNullable(templates.get(name)); }
    public void setTemplate(String name, TemplateSettings s) {
        if (name == null || name.isBlank()) throw new IllegalArgumentException("template name is empty");
        templates.put(name, Objects.requireNonNull(s));
    }
    public void removeTemplate(String name) { templates.remove(name); }

    public MappingOptions mapping() { return mapping; }
    public void setMapping(MappingOptions m) { mapping = Objects.requireNonNull(m); }

    /** The face crafted from the standard face (Craft mode), if one was crafted. */
    public Optional<CraftState> craft() { return Optional.ofNullable(craft); }

    /** Sets the crafted face, or null for none (the standard face). */
    public void setCraft(CraftState c) { craft = c; }

    /** The face painted from an example photo (Craft → Paint from photo…), if one was painted. */
    public Optional<ProjectPainting> painting() { return Optional.ofNullable(painting); }

    /** Sets the painted face, or null for none. */
    public void setPainting(ProjectPainting p) { painting = p; }

    /** Problems of consistency (a contour refers to a missing correspondence), one line each; empty if none. */
    public List<String> problems() {
        List<String> out = new ArrayList<>();
        for (FeatureContour c : contours.values()) {
            for (int id : c.ids()) if (!correspondences.contains(id)) out.add("contour " + c.name()
                    + " refers to missing correspondence " + id);
        }
        return out;
    }
}
