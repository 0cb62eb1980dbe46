package org.facefit.ui.edit;

import org.facefit.correspond.Correspondence;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Bounds;
import org.facefit.project.Project;
import org.facefit.render.Camera;
import org.joml.Vector3f;

/** The default project's mapping session behind a controller with a fixed 800 × 800 front camera and a local undo. */
final class EditFixture {
    static final int SIZE = 800;
    static final int TEXTURE = 512;
    final SessionEditModel model;
    final ViewPort view;
    final LocalUndo undo = new LocalUndo();
    final EditController controller;

    EditFixture() {
        this(true);
    }

    /**
     * @param untangle whether the session runs its untangle stage (as the application does); off only
     *                 for tests that never look at the texture map (picking: rays and the mesh), where
     *                 it would be the fixture's main cost (a cold untangle of the head, ~0.4 s)
     */
    EditFixture(boolean untangle) {
        model = new SessionEditModel(new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), TEXTURE, TEXTURE).untangle(untangle));
        Camera camera = Camera.of(Camera.Preset.FRONT, Bounds.of(model.mesh())).zoom(0.5);
        view = ViewPort.fixed(camera, SIZE, SIZE);
        controller = new EditController(model, view, undo);
    }

    /** Window position of a correspondence's mesh end. */
    Vector3f screenOf(Correspondence c) {
        double[] p = c.mesh().position(model.mesh(), new double[3]);
        return view.project(p[0], p[1], p[2]);
    }

    /**
     * Where the shown map sends {@code p}, in texture pixels ({@code x = u·W}, {@code y = (1 − v)·H}):
     * a texture end that agrees with the mapping, as a user clicking the photo at the same feature
     * would give. An arbitrary texture end far from it folds about 2,000 triangles that the untangle
     * cannot open in its six rounds (3 s per remap on the embedded head instead of 0.4 s).
     */
    static TexturePoint mappedTexturePoint(EditModel m, SurfacePoint p) {
        double[] uv = m.uvs();
        double u = 0, v = 0;
        if (p.isVertex()) {
            u = uv[2 * p.vertex()];
            v = uv[2 * p.vertex() + 1];
        } else {
            double[] b = {p.b0(), p.b1(), p.b2()};
            for (int k = 0; k < 3; k++) {
                int w = m.mesh().vertex(p.triangle(), k);
                u += b[k] * uv[2 * w];
                v += b[k] * uv[2 * w + 1];
            }
        }
        return new TexturePoint(u * m.textureWidth(), (1 - v) * m.textureHeight());
    }

    static double maxDifference(double[] a, double[] b) {
        double m = 0;
        for (int i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
        return m;
    }
}
