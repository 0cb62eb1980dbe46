package org.facefit.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;

/** {@code ./facefit new-project}: a project for a photo with every feature point suggested. */
public final class NewProjectCommand implements Command {
    @Override public String name() { return "new-project"; }

    @Override public String summary() { return "a project for a photo (and a head mesh) with every feature point suggested"; }

    @Override
    public String usage() {
        return """
                Usage: ./facefit new-project --photo PHOTO [--mesh MESH] --out P.json
                Builds the default project's 58 correspondences and 4 contours for PHOTO: each texture
                point placed from the photo's face landmarks (docs/landmarks-suggest.md). The mesh side
                is the embedded head's checked points; with --mesh, the points are found on that head:
                it is rendered from the front offscreen, the same detector runs on the render and the
                landmarks are lifted onto its surface (needs OpenGL). A photo with no face: one line
                "PHOTO: no face found", exit 3, nothing written.
                Options:
                  --photo FILE   the photo (PNG, JPEG, BMP; required)
                  --mesh FILE    a head mesh (OBJ, PLY, STL, glTF), +y up, facing +z
                  --out FILE     the project to write (required)
                """;
    }

    @Override
    public int run(List<String> argv, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("photo").option("mesh").option("out").parse(argv);
        if (!a.positional().isEmpty()) {
            throw new CliException("unexpected argument '" + a.positional().get(0) + "' (see ./facefit new-project --help)");
        }
        Path photo = Path.of(a.require("photo"));
        Path file = Path.of(a.require("out"));
        PhotoSuggestion s = PhotoSuggestion.of(photo).requireFace();
        Project p = s.project();
        if (a.has("mesh")) MeshSuggestion.place(p, a.path("mesh"), out);
        try {
            ProjectIO.write(p, file);
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 1);
        }
        out.println(s.summary());
        out.println("wrote " + file + " (" + p.correspondences().size() + " correspondences, " + p.contours().size() + " contours)");
        return 0;
    }
}
