package org.facefit.cli;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.mesh.io.TextureFiles;
import org.facefit.project.Project;

/** A project's head and photo read from its sources (the embedded ones by name); unreadable files as exit 2. */
final class ProjectSources {
    private ProjectSources() {
    }

    static Mesh loadMesh(Project p) throws CliException {
        if (p.meshSource().equals(Project.EMBEDDED_HEAD)) return EmbeddedData.genericHead();
        try {
            return MeshIO.read(p.resolve(p.meshSource()));
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 2);
        }
    }

    static InterleavedU8 loadTexture(Project p) throws CliException {
        if (p.textureSource().equals(Project.EMBEDDED_PORTRAIT)) {
            try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
                return ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
            } catch (IOException e) {
                throw new IllegalStateException("embedded photo unreadable: " + e.getMessage(), e);
            }
        }
        try {
            return TextureFiles.read(p.resolve(p.textureSource()));
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 2);
        }
    }
}
