package org.facefit.ui.paint;

import java.awt.image.BufferedImage;
import org.facefit.mesh.Mesh;
import org.facefit.ui.view.GLView;

/**
 * The main window's 3D view as a {@link HeadView}: it shows either the project's head (the mesh and texture the window
 * loads and the mapping editor updates, handed in by {@link #headMesh} and {@link #headTexture}) or a painted face.
 * While a painting is shown the head's updates are kept, not drawn, so a mesh or texture loaded in the background (a
 * project being opened, the rendering texture of the mapping) never covers the painting; {@link #showHead} draws
 * the latest of them. Event thread only.
 */
public final class MainHeadView implements HeadView {
    private final GLView view;
    private final Runnable textured;
    private Mesh headMesh;
    private BufferedImage headTexture;
    private boolean painted;

    MainHeadView(GLView view, Runnable textured) {
        this.view = view;
        this.textured = textured;
    }

    /** The project's head to show (drawn unless a painting is shown). */
    public void headMesh(Mesh m) {
        headMesh = m;
        if (!painted) view.setMesh(m);
    }

    /** The head's texture to show (drawn unless a painting is shown). */
    public void headTexture(BufferedImage t) {
        headTexture = t;
        if (!painted) view.setTexture(t);
    }

    /** Whether a painted face is shown. */
    public boolean showsPainting() { return painted; }

    @Override
    public Mesh mesh() { return view.mesh(); }

    @Override
    public BufferedImage texture() { return view.texture(); }

    @Override
    public void showPainted(Mesh mesh, BufferedImage texture) {
        painted = true;
        view.setMesh(mesh);
        view.setTexture(texture);
        textured.run();
        view.fit();
    }

    @Override
    public void showHead() {
        if (!painted) return;
        painted = false;
        if (headMesh != null) view.setMesh(headMesh);
        if (headTexture != null) view.setTexture(headTexture);
        view.fit();
    }
}
