package org.facefit.ui.edit;

import org.facefit.correspond.Correspondence;
import org.facefit.data.EmbeddedData;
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
        model = SessionEditModel.of(Project.defaultProject(), EmbeddedData.genericHead(), TEXTURE, TEXTURE);
        Camera camera = Camera.of(Camera.Preset.FRONT, Bounds.of(model.mesh())).zoom(0.5);
        view = ViewPort.fixed(camera, SIZE, SIZE);
        controller = new EditController(model, view, undo);
    }

    /** Window position of a correspondence's mesh end. */
    Vector3f screenOf(Correspondence c) {
        double[] p = c.mesh().position(model.mesh(), new double[3]);
        return view.project(p[0], p[1], p[2]);
    }

    static double maxDifference(double[] a, double[] b) {
        double m = 0;
        for (int i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
        return m;
    }
}
