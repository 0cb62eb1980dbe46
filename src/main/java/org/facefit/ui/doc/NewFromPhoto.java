package org.facefit.ui.doc;

import boofcv.struct.image.InterleavedU8;
import java.awt.Component;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Consumer;
import org.facefit.image.io.ImageFiles;
import org.facefit.landmarks.FaceModels;
import org.facefit.landmarks.LandmarkResult;
import org.facefit.landmarks.PhotoLandmarker;
import org.facefit.landmarks.PointSuggester;
import org.facefit.landmarks.ProjectSuggester;
import org.facefit.landmarks.SuggestedPoint;
import org.facefit.project.Project;

/**
 * File → New from photo…: the default project on a photo with every texture point suggested from
 * the photo's face landmarks (docs/landmarks-suggest.md), built off the event thread with progress
 * and Cancel; a photo without a face is one message ("PHOTO: no face found"), nothing replaced.
 */
public final class NewFromPhoto {
    private NewFromPhoto() {
    }

    /** The project for {@code photo}, or a failure message; {@code done} runs on the event thread. */
    public static LongTask<Project> start(Component owner, Path photo, Consumer<Project> done, Consumer<String> failed) {
        return LongTask.of(owner, "Suggesting points on " + photo.getFileName(), pr -> {
            pr.update(0.05, "Reading the photo…");
            InterleavedU8 img = ImageFiles.read(photo);
            pr.check();
            pr.update(0.3, "Loading the face models…");
            try (FaceModels models = FaceModels.load()) {
                pr.check();
                pr.update(0.6, "Finding the face…");
                LandmarkResult r = new PhotoLandmarker(models).landmarks(img);
                pr.check();
                if (!r.found()) throw new IllegalArgumentException(photo.getFileName() + ": " + LandmarkResult.NO_FACE);
                List<SuggestedPoint> pts = PointSuggester.embedded().suggest(r.require());
                return ProjectSuggester.newProject(photo.toAbsolutePath().normalize().toString(), pts);
            }
        }).onSuccess(done).onError(failed).start();
    }
}
