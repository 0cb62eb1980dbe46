package org.facefit.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import org.facefit.image.io.ImageFiles;
import org.facefit.landmarks.LandmarkOverlay;
import org.facefit.landmarks.LandmarksJson;

/** {@code ./facefit landmarks}: the face landmarks of a photo and the FaceFit points suggested from them. */
public final class LandmarksCommand implements Command {
    @Override public String name() { return "landmarks"; }

    @Override public String summary() { return "face landmarks of a photo (MediaPipe models) and the suggested feature points, as JSON"; }

    @Override
    public String usage() {
        return """
                Usage: ./facefit landmarks PHOTO --out L.json [--overlay L.png]
                Finds the largest face in PHOTO (other faces are listed), its 468 MediaPipe FaceMesh
                landmarks and two irises, and the default project's 58 feature points placed from them
                (docs/landmarks-suggest.md). Writes L.json: image size, found, the face's box, score and
                presence, landmarks_xyz (478 x, y, z in photo pixels), points (name, texture, confidence),
                otherFaces (boxes). A photo with no face gives one line "PHOTO: no face found", exit 3,
                and L.json with found = false.
                Options:
                  --out FILE       the landmarks JSON (required)
                  --overlay FILE   a PNG of the photo with the landmarks, points and boxes drawn
                """;
    }

    @Override
    public int run(List<String> argv, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("out").option("overlay").parse(argv);
        if (a.positional().size() != 1) throw new CliException("expected one PHOTO (see ./facefit landmarks --help)");
        Path photo = Path.of(a.positional().get(0));
        Path json = Path.of(a.require("out"));
        PhotoSuggestion s = PhotoSuggestion.of(photo);
        try {
            LandmarksJson.write(json, photo.toString(), s.result(), s.points());
            if (a.has("overlay")) ImageFiles.writePng(LandmarkOverlay.draw(s.image(), s.result(), s.points()), a.path("overlay"));
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 1);
        }
        s.requireFace();
        out.println(s.summary());
        return 0;
    }
}
