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

/**
 * The landmark pipeline as the commands use it: read the photo, find the face, suggest the points. {@code image} is
 * the photo as decoded, possibly reduced ({@code fileWidth} × {@code fileHeight} is the file's size); the suggested
 * points are in the file's pixels.
 */
record PhotoSuggestion(Path photo, InterleavedU8 image, int fileWidth, int fileHeight, LandmarkResult result,
        List<SuggestedPoint> points) {
    /** Exit code when the photo holds no face. */
    static final int NO_FACE_EXIT = 3;

    static PhotoSuggestion of(Path photo) throws CliException {
        return of(photo, Integer.MAX_VALUE);
    }

    /**
     * The same on the photo decoded at most {@code maxSide} pixels a side ({@link ImageFiles#readToFit}: a large photo
     * is never held at full size); the points are scaled back to the file's pixels.
     */
    static PhotoSuggestion of(Path photo, int maxSide) throws CliException {
        ImageFiles.Fitted f;
        try {
            f = ImageFiles.readToFit(photo, maxSide);
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 2);
        }
        LandmarkResult r;
        try (FaceModels models = FaceModels.load()) {
            r = new PhotoLandmarker(models).landmarks(f.image());
        }
        double sx = 1 / f.scaleX(), sy = 1 / f.scaleY();
        List<SuggestedPoint> pts = r.face().map(PointSuggester.embedded()::suggest).orElse(List.of()).stream()
                .map(q -> new SuggestedPoint(q.name(), q.x() * sx, q.y() * sy, q.confidence())).toList();
        return new PhotoSuggestion(photo, f.image(), f.fileWidth(), f.fileHeight(), r, pts);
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
        double sx = (double) fileWidth / image.width, sy = (double) fileHeight / image.height;
        return String.format(java.util.Locale.ROOT, "%s: face at %.0f,%.0f %.0fx%.0f px (score %.2f), %d points suggested%s",
                photo, d.x0() * sx, d.y0() * sy, d.width() * sx, d.height() * sy, d.score(), points.size(),
                result.others().isEmpty() ? "" : ", " + result.others().size() + " other face(s) listed, the largest taken");
    }

    /** The default project on this photo, every texture point suggested. */
    Project project() {
        return org.facefit.landmarks.ProjectSuggester.newProject(photo.toAbsolutePath().normalize().toString(), points);
    }
}
