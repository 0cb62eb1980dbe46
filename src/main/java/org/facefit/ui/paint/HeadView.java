package org.facefit.ui.paint;

import java.awt.image.BufferedImage;
import org.facefit.mesh.Mesh;
import org.facefit.ui.view.GLView;

/** Where a painted head is shown: the mesh and texture of a view, read and replaced together. */
public interface HeadView {
    Mesh mesh();

    BufferedImage texture();

    /** Shows {@code mesh} with {@code texture} (event thread). */
    void show(Mesh mesh, BufferedImage texture);

    /** The main window's 3D view; {@code textured} switches it to the textured mode. */
    static HeadView of(GLView view, Runnable textured) {
        return new HeadView() {
            @Override
            public Mesh mesh() {
                return view.mesh();
            }

            @Override
            public BufferedImage texture() {
                return view.texture();
            }

            @Override
            public void show(Mesh mesh, BufferedImage texture) {
                if (mesh != null) view.setMesh(mesh);
                if (texture != null) view.setTexture(texture);
                textured.run();
                view.fit();
            }
        };
    }
}
