package org.facefit.ui.edit;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.Correspondences;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.project.TemplateSettings;
import org.facefit.template.FeatureTemplate;
import org.facefit.template.MouthTemplate;

/**
 * {@link EditModel} on a {@link MappingSession}. The session keeps its mouth template open (five
 * curves); a closed mouth (§4.4: the two middle curves merged) is presented here as a
 * {@link MouthTemplate} in state {@code CLOSED} whose parameter vector has {@code w_middle, h_middle},
 * and is driven as an open one with both middle curves equal.
 */
public final class SessionEditModel implements EditModel {
    private final MappingSession session;
    private final Set<String> closed = new HashSet<>();
    private String problem;

    /**
     * A session that has been precomputed and had its templates fitted (does both if not); template
     * parameters stored in the project (a saved drag) are applied on top of the fit.
     */
    public SessionEditModel(MappingSession session) {
        this.session = session;
        session.uvs();
        if (session.templateNames().isEmpty()) session.fitTemplates();
        applyStoredTemplates();
    }

    private void applyStoredTemplates() {
        boolean any = false;
        for (String name : session.templateNames()) {
            TemplateSettings stored = session.project().template(name).orElse(null);
            if (stored == null || stored.parameters().isEmpty()) continue;
            List<String> names = session.templateParameterNames(name);
            double[] p = session.templateParameters(name);
            for (Map.Entry<String, Double> e : stored.parameters().entrySet()) {
                int i = names.indexOf(e.getKey());
                if (i >= 0) p[i] = e.getValue();
            }
            if (!stored.open()) closed.add(name);
            session.setTemplateParameters(name, p);
            any = true;
        }
        if (any) session.endDrag();
    }

    /**
     * Writes the session's parameters of {@code name} into the project, so that saving the document
     * keeps the result of a drag (Project.templates, docs/project-format.md).
     */
    private void storeTemplate(String name) {
        List<String> names = session.templateParameterNames(name);
        double[] p = session.templateParameters(name);
        Map<String, Double> values = new LinkedHashMap<>();
        for (int i = 0; i < names.size(); i++) values.put(names.get(i), p[i]);
        session.project().setTemplate(name, new TemplateSettings(isOpen(name), values));
    }

    /** The default project on the embedded head (mesh and texture size given: the caller loads them). */
    public static SessionEditModel of(Project project, Mesh mesh, int textureWidth, int textureHeight) {
        return new SessionEditModel(new MappingSession(project, mesh, textureWidth, textureHeight));
    }

    public MappingSession session() { return session; }

    @Override public Mesh mesh() { return session.mesh(); }
    @Override public int textureWidth() { return session.textureWidth(); }
    @Override public int textureHeight() { return session.textureHeight(); }
    @Override public double[] uvs() { return session.uvs(); }
    @Override public Correspondences correspondences() { return session.project().correspondences(); }
    @Override public List<FeatureContour> contours() { return session.project().contours(); }

    @Override
    public Correspondence addCorrespondence(SurfacePoint mesh, TexturePoint texture, String name, FeatureContour.Name contour, int position) {
        Project p = session.project();
        if (contour != null && p.contour(contour).isPresent()) {
            int id = p.correspondences().nextId();
            try {
                session.addCorrespondence(contour, position, mesh, texture, name);
                problem = null;
            } catch (IllegalArgumentException e) {
                // Added to the project, but the mapping fails with it (e.g. a contour crossing itself): keep it, report.
                if (!p.correspondences().contains(id)) throw e;
                problem = e.getMessage();
            }
            return p.correspondences().byId(id);
        }
        if (contour != null) {
            Correspondence c = p.correspondences().add(mesh, texture, name);
            p.setContour(new FeatureContour(contour, true, List.of(c.id())));
            remap();
            return c;
        }
        Correspondence c = p.correspondences().add(mesh, texture, name);
        remap();
        return c;
    }

    @Override
    public void removeCorrespondence(int id) {
        session.removeCorrespondence(id);
    }

    @Override
    public void moveTexturePoint(int id, TexturePoint p) {
        session.moveTexturePoint(id, p.x(), p.y());
    }

    @Override
    public void moveMeshPoint(int id, SurfacePoint p) {
        SurfacePoint old = correspondences().byId(id).mesh();
        try {
            session.moveMeshPoint(id, p);
        } catch (IllegalArgumentException e) {
            session.moveMeshPoint(id, old);
            throw e;
        }
    }

    @Override
    public void restore(List<Correspondence> list, List<FeatureContour> contours) {
        Project p = session.project();
        p.correspondences().clear();
        for (Correspondence c : list) p.correspondences().add(c);
        for (FeatureContour c : p.contours()) p.removeContour(c.name());
        for (FeatureContour c : contours) p.setContour(c);
        remap();
    }

    /**
     * Re-runs the whole mapping. A project that cannot be mapped yet (a new contour with fewer than
     * three points) keeps its edit; the one-line reason is in {@link #problem()}.
     */
    private void remap() {
        try {
            session.precompute();
            session.solve();
            problem = null;
        } catch (IllegalArgumentException e) {
            problem = e.getMessage();
        }
    }

    @Override
    public String problem() { return problem; }

    @Override
    public List<String> templateNames() { return session.templateNames(); }

    @Override
    public FeatureTemplate template(String name) {
        FeatureTemplate t = session.template(name);
        if (closed.contains(name) && t instanceof MouthTemplate m) m.setState(MouthTemplate.State.CLOSED);
        return t;
    }

    /** The session's (open) parameter vector for a vector in this model's view of the template. */
    private double[] sessionParameters(String name, double[] params) {
        if (!closed.contains(name)) return params;
        MouthTemplate m = (MouthTemplate) template(name);
        m.setParameters(params);
        m.setState(MouthTemplate.State.OPEN);
        return m.parameters();
    }

    @Override public void beginDrag() { }

    @Override
    public void dragTemplate(String name, double[] parameters) {
        session.setTemplateParameters(name, sessionParameters(name, parameters));
    }

    @Override
    public void endDrag() {
        session.endDrag();
        for (String name : session.templateNames()) storeTemplate(name);
    }

    @Override
    public void setTemplate(String name, double[] parameters) {
        session.setTemplateParameters(name, sessionParameters(name, parameters));
        session.endDrag();
        storeTemplate(name);
    }

    @Override
    public boolean isOpen(String name) { return !closed.contains(name); }

    @Override
    public void setOpen(String name, boolean open) {
        FeatureTemplate t = session.template(name);
        if (!(t instanceof MouthTemplate m)) throw new IllegalArgumentException(name + " cannot be opened or closed (only the mouth)");
        if (open == isOpen(name)) return;
        if (open) {
            closed.remove(name);
        } else {
            // Closing averages the middle curves (MouthTemplate.setState); drive the session to that shape.
            m.setState(MouthTemplate.State.CLOSED);
            m.setState(MouthTemplate.State.OPEN);
            closed.add(name);
            session.setTemplateParameters(name, m.parameters());
            session.endDrag();
        }
        storeTemplate(name);
    }

    /** Names in a list (for tests). */
    List<String> closedTemplates() { return new ArrayList<>(closed); }
}
