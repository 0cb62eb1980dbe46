package org.facefit.paint.job;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.Locale;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.landmarks.FaceLandmarks;
import org.facefit.landmarks.FaceModels;
import org.facefit.landmarks.LandmarkResult;
import org.facefit.landmarks.PhotoLandmarker;
import org.facefit.mesh.io.TextureFiles;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;

/**
 * The example of a painting (crafting paper §4): a photo, the colour palette, with its 478 MediaPipe landmarks
 * found by {@link PhotoLandmarker}. Read from a photo file or from a project (its texture), or the embedded portrait.
 *
 * @param name      what the user named (file or "embedded portrait"), for messages
 * @param photo     the photo, RGBA
 * @param landmarks its face's landmarks in photo pixels
 */
public record PaintExample(String name, InterleavedU8 photo, FaceLandmarks landmarks) {
    /** The embedded default portrait. */
    public static PaintExample embedded() {
        InterleavedU8 img;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            img = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        } catch (IOException e) {
            throw new IllegalStateException("embedded photo unreadable: " + e.getMessage(), e);
        }
        return of("embedded portrait", img);
    }

    /**
     * A photo file, or a project ({@code .json}) whose texture is the photo. Unreadable files and photos without a
     * face end in an {@link IOException} or {@link PaintInputException} whose message names the file.
     */
    public static PaintExample read(Path file) throws IOException {
        String n = file.getFileName() == null ? "" : file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (n.endsWith(".json")) {
            Project p = ProjectIO.read(file);
            if (p.textureSource().equals(Project.EMBEDDED_PORTRAIT)) return embedded();
            if (Project.isEmbedded(p.textureSource())) {
                throw new PaintInputException(file + ": its texture " + p.textureSource() + " is not a photo");
            }
            Path photo = p.resolve(p.textureSource());
            return of(photo.toString(), TextureFiles.read(photo));
        }
        return of(file.toString(), ImageFiles.read(file));
    }

    /** Finds the face in {@code photo}; none: a {@link PaintInputException} "NAME: no face found". */
    public static PaintExample of(String name, InterleavedU8 photo) {
        LandmarkResult r;
        try (FaceModels models = FaceModels.load()) {
            r = new PhotoLandmarker(models).landmarks(photo);
        }
        if (!r.found()) throw new PaintInputException(name + ": " + LandmarkResult.NO_FACE + " (painting needs a face on the photo)");
        return new PaintExample(name, photo, r.require());
    }
}
