package org.facefit.cli;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshReadResult;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;

/**
 * A project's head as {@code render} shows it by default: mapped (the project's correspondences, the
 * fold-free map; FaceFit paper §4.3), its UVs in the mesh, with the rendering texture ({@link
 * MapOutputs#renderingTexture}: the photo with the rest of the head filled) and the caps behind its openings
 * ({@link MapOutputs#capped}) — what the app and
 * {@code map} show, not the head's own UVs with the photo on them.
 */
final class MappedHead {
    private MappedHead() {
    }

    /** {@code project}: a project file, or null for the embedded default project. */
    static MeshReadResult of(Path project) throws CliException {
        Project p;
        try {
            p = project != null ? ProjectIO.read(project) : Project.defaultProject();
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 2);
        }
        Mesh mesh = ProjectSources.loadMesh(p);
        InterleavedU8 photo = ProjectSources.loadTexture(p);
        MappingSession s = new MappingSession(p, mesh, photo.width, photo.height);
        try {
            s.solve();
        } catch (IllegalArgumentException e) {
            throw new CliException((project != null ? project.toString() : "default project") + ": cannot map: " + e.getMessage(), 2);
        }
        s.uvs(); // writes the map into the mesh's UVs
        InterleavedU8 texture = MapOutputs.renderingTexture(s, mesh, photo, new ObjectMapper().createObjectNode());
        return new MeshReadResult(MapOutputs.capped(s, mesh).mesh(), List.of(), texture);
    }
}
