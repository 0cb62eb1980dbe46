package org.facefit.cli;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.facefit.image.io.ImageFiles;
import org.facefit.landmarks.FaceModels;
import org.facefit.landmarks.LandmarkResult;
import org.facefit.landmarks.PhotoLandmarker;
import org.facefit.landmarks.PointSuggester;
import org.facefit.landmarks.SuggestedPoint;
import org.facefit.project.Project;

/** The landmark pipeline as the commands use it: read the photo, find the face, suggest the points. */
record PhotoSuggestion(Path photo, InterleavedU8 image, LandmarkResult result, List<SuggestedPoint> points) {
    /** Exit code when the photo holds no face. */
    static final int NO_FACE_EXIT = 3;

    static PhotoSuggestion of(Path photo) throws CliException {
        InterleavedU8 img;
        try {
            img = ImageFiles.read(photo);
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 2);
        }
        LandmarkResult r;
        try (FaceModels models = FaceModels.load()) {
            r = new PhotoLandmarker(models).landmarks(img);
        }
        List<SuggestedPoint> pts = r.face().map(PointSuggester.embedded()::suggest).orElse(List.of());
        return new PhotoSuggestion(photo, img, r, pts);
    }

    /** Throws the one-line "PHOTO: no face found" error when there is no face. */
    PhotoSuggestion requireFace() throws CliException {
        if (!result.found()) throw new CliException(photo + ": " + LandmarkResult.NO_FACE, NO_FACE_EXIT);
        return this;
    }

    /** A one-line summary: the face's box and how many other faces were seen. */
    String summary() {
        if (!result.found()) return photo + ": " + LandmarkResult.NO_FACE;
        var d = result.require().detection();
        return String.format(java.util.Locale.ROOT, "%s: face at %.0f,%.0f %.0fx%.0f px (score %.2f), %d points suggested%s",
                photo, d.x0(), d.y0(), d.width(), d.height(), d.score(), points.size(),
                result.others().isEmpty() ? "" : ", " + result.others().size() + " other face(s) listed, the largest taken");
    }

    /** The default project on this photo, every texture point suggested. */
    Project project() {
        return org.facefit.landmarks.ProjectSuggester.newProject(photo.toAbsolutePath().normalize().toString(), points);
    }
}
