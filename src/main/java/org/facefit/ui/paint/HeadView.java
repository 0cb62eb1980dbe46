package org.facefit.ui.paint;

import java.awt.image.BufferedImage;
import org.facefit.mesh.Mesh;
import org.facefit.ui.view.GLView;

/** Where a painted face is shown instead of the project's head: the mesh and texture shown, and the two ways to change them. */
public interface HeadView {
    /** The mesh shown. */
    Mesh mesh();

    /** The texture shown. */
    BufferedImage texture();

    /** Shows the painted face with its texture in place of the head (event thread). */
    void showPainted(Mesh mesh, BufferedImage texture);

    /** Shows the project's head and its texture again (event thread). */
    void showHead();

    /** The main window's 3D view; {@code textured} switches it to the textured mode. */
    static MainHeadView of(GLView view, Runnable textured) {
        return new MainHeadView(view, textured);
    }
}
