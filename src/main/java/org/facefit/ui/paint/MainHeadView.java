package org.facefit.ui.paint;

import java.awt.image.BufferedImage;
import org.facefit.mesh.Mesh;
import org.facefit.texture.OpeningCaps;
import org.facefit.ui.view.GLView;

/**
 * The main window's 3D view as a {@link HeadView}: it shows either the project's head (the mesh and texture the window
 * loads and the mapping editor updates, handed in by {@link #headMesh} and {@link #headTexture}) or a painted face.
 * While a painting is shown the head's updates are kept, not drawn, so a mesh or texture loaded in the background (a
 * project being opened, the rendering texture of the mapping) never covers the painting; {@link #showHead} draws
 * the latest of them, with the caps the mapping editor gave the head ({@link #mappingStarted}). Event thread only.
 */
public final class MainHeadView implements HeadView {
    private final GLView view;
    private final Runnable textured;
    private Mesh headMesh, paintedMesh;
    private BufferedImage headTexture, paintedTexture;
    private OpeningCaps.Plan headCaps;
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

    /**
     * The head mapped anew ({@code m}, the same head as shown with other UVs) and its texture: both shown at once, the
     * camera where it is, unless a painting is shown.
     */
    public void headMapped(Mesh m, BufferedImage t) {
        headMesh = m;
        headTexture = t;
        if (painted) return;
        view.replaceMesh(m);
        view.setTexture(t);
    }

    /** Whether a painted face is shown. */
    public boolean showsPainting() { return painted; }

    @Override
    public Mesh mesh() { return view.mesh(); }

    @Override
    public BufferedImage texture() { return view.texture(); }

    /**
     * After the mapping editor (re)started on the head: it gives the view the head's caps ({@link GLView#setCaps}), which
     * are kept for the head while a painting stays shown.
     */
    public void mappingStarted() {
        if (!painted) return;
        headCaps = view.capsPlan();
        view.setMesh(paintedMesh);
        view.setTexture(paintedTexture);
    }

    @Override
    public void showPainted(Mesh mesh, BufferedImage texture) {
        if (!painted) headCaps = view.capsPlan();
        painted = true;
        paintedMesh = mesh;
        paintedTexture = texture;
        view.setMesh(mesh);
        view.setTexture(texture);
        textured.run();
        view.fit();
    }

    @Override
    public void showHead() {
        if (!painted) return;
        painted = false;
        paintedMesh = null;
        paintedTexture = null;
        if (headMesh != null) view.setMesh(headMesh);
        if (headMesh != null && headCaps != null && headCaps.headVertices() == headMesh.vertexCount()) view.setCaps(headCaps);
        if (headTexture != null) view.setTexture(headTexture);
        view.fit();
    }
}
