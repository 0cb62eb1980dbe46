package org.facefit.ui.edit;

import java.util.List;
import java.util.function.BooleanSupplier;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.Correspondences;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.ProjectTemplates;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.template.FeatureTemplate;

/**
 * {@link EditModel} on a {@link MappingSession}. The open/closed state of the mouth (§4.4: closed =
 * middle curves 1 and 2 merged) is the session's ({@link MappingSession#setTemplateOpen}); template
 * changes are written into the project ({@link ProjectTemplates}).
 */
public final class SessionEditModel implements EditModel {
    private final MappingSession session;
    private String problem;
    /** Runs before every change (waits for a drag preparation on another thread: {@link DragWorker#awaitPrepared}). */
    private volatile Runnable beforeChange = () -> { };

    /** Called at the start of every change of the session, on the changing thread. */
    public void setBeforeChange(Runnable r) {
        beforeChange = r == null ? () -> { } : r;
    }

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
        ProjectTemplates.apply(session);
    }

    /**
     * Writes the session's open state and parameters of {@code name} into the project, so that saving
     * the document keeps the result of a drag (Project.templates, docs/project-format.md).
     */
    private void storeTemplate(String name) {
        ProjectTemplates.store(session, name);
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
    public Correspondence addCorrespondence(SurfacePoint mesh, TexturePoint texture, String name, FeatureContour.Name contour,
                                            int position) {
        beforeChange.run();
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
        beforeChange.run();
        session.removeCorrespondence(id);
    }

    @Override
    public void moveTexturePoint(int id, TexturePoint p) {
        beforeChange.run();
        session.moveTexturePoint(id, p.x(), p.y());
    }

    @Override
    public void moveMeshPoint(int id, SurfacePoint p) {
        beforeChange.run();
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
        beforeChange.run();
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
    public FeatureTemplate template(String name) { return session.template(name); }

    @Override public void beginDrag() { }

    @Override
    public void dragTemplate(String name, double[] parameters) {
        beforeChange.run();
        session.setTemplateParameters(name, parameters);
    }

    @Override
    public void endDrag() {
        beforeChange.run();
        session.endDrag();
        for (String name : session.templateNames()) storeTemplate(name);
    }

    @Override
    public void setStop(BooleanSupplier stop) { session.setUntangleStop(stop); }

    @Override
    public boolean wasStopped() { return session.untangleStopped(); }

    @Override
    public boolean isSettled() { return session.isSettled(); }

    @Override
    public void settle() {
        beforeChange.run();
        session.settle();
    }

    @Override
    public void setTemplate(String name, double[] parameters) {
        beforeChange.run();
        session.setTemplateParameters(name, parameters);
        session.endDrag();
        storeTemplate(name);
    }

    @Override
    public boolean isOpen(String name) { return session.isTemplateOpen(name); }

    /** Opens or closes the template in the session ({@link MappingSession#setTemplateOpen}) and stores it in the project. */
    @Override
    public void setOpen(String name, boolean open) {
        beforeChange.run();
        if (open == isOpen(name)) return;
        session.setTemplateOpen(name, open);
        storeTemplate(name);
    }
}
