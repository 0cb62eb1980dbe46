package org.facefit.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.facefit.correspond.SurfacePoint;
import org.facefit.landmarks.FaceModels;
import org.facefit.landmarks.LandmarkResult;
import org.facefit.landmarks.MeshPointFinder;
import org.facefit.landmarks.PhotoLandmarker;
import org.facefit.landmarks.PointSuggester;
import org.facefit.landmarks.ProjectSuggester;
import org.facefit.landmarks.SuggestedPoint;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.project.Project;
import org.facefit.render.FrontView;
import org.facefit.render.GlUnavailableException;

/** Feature points on a user's head mesh: front render, the landmark pipeline on it, lifted to the surface. */
final class MeshSuggestion {
    /** Side of the square front render the detector sees. */
    static final int RENDER_SIZE = 768;

    private MeshSuggestion() {
    }

    /** Name → surface point on the mesh. */
    static Map<String, SurfacePoint> find(Mesh mesh, String what) throws CliException {
        FrontView view;
        try {
            view = FrontView.render(mesh, RENDER_SIZE);
        } catch (GlUnavailableException e) {
            throw new CliException(what + ": cannot render it to find its feature points: " + e.getMessage(), 4);
        }
        LandmarkResult r;
        try (FaceModels models = FaceModels.load()) {
            r = new PhotoLandmarker(models).landmarks(view.image());
        }
        if (!r.found()) throw new CliException(what + ": " + LandmarkResult.NO_FACE + " on its front render", PhotoSuggestion.NO_FACE_EXIT);
        List<SuggestedPoint> pts = PointSuggester.embedded().suggest(r.require());
        return MeshPointFinder.lift(pts, view::pick, view.depthTolerance(), view::rim);
    }

    /** Reads the mesh, finds its points and moves the project's mesh side onto it. */
    static void place(Project p, Path meshFile, PrintStream out) throws CliException {
        Mesh mesh;
        try {
            mesh = MeshIO.read(meshFile);
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 2);
        }
        Map<String, SurfacePoint> pts = find(mesh, meshFile.toString());
        long named = p.correspondences().all().stream().filter(c -> c.name() != null).count();
        if (pts.size() < named) {
            throw new CliException(meshFile + ": " + (named - pts.size()) + " of " + named
                    + " feature points missed the surface on its front render", 3);
        }
        ProjectSuggester.placeMesh(p, meshFile.toAbsolutePath().normalize().toString(), pts);
        out.println(meshFile + ": " + pts.size() + " of " + p.correspondences().size() + " mesh points found on its front render");
    }
}
