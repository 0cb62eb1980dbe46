package org.facefit.ui.paint;

import java.awt.image.BufferedImage;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.paint.job.SavedPaintings;
import org.facefit.project.ProjectPainting;

/**
 * A painting as the project keeps it and as the view shows it: the saved record and the face and texture decoded
 * from it once.
 */
record ShownPainting(ProjectPainting saved, Mesh mesh, BufferedImage texture) {
    /** Decodes a saved painting (a painting for another topology: {@link org.facefit.paint.job.PaintInputException}). */
    static ShownPainting of(ProjectPainting p) {
        return new ShownPainting(p, SavedPaintings.mesh(p), ImageFiles.toBufferedImage(SavedPaintings.texture(p)));
    }
}
