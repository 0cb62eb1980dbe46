package org.facefit.landmarks;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;

/** The two portraits the landmark tests start from, with MediaPipe's own 478 landmarks of each. */
final class Portraits {
    static final String BIDEN_JPG = "/org/facefit/landmarks/biden_whitehouse_pd.jpg";
    static final String BIDEN_LANDMARKS = "/org/facefit/landmarks/biden_whitehouse_pd.mediapipe478.json";
    /** The example project of the second portrait, its 76 texture points checked by eye (examples/README.md). */
    static final java.nio.file.Path BIDEN_PROJECT = java.nio.file.Path.of("examples", "biden_whitehouse_pd.facefit.json");

    private Portraits() {
    }

    static InterleavedU8 astronaut() throws IOException { return image(EmbeddedData.PHOTO_PNG); }
    static InterleavedU8 biden() throws IOException { return image(BIDEN_JPG); }
    static double[][] astronautReference() throws IOException { return reference(EmbeddedData.PHOTO_LANDMARKS); }
    static double[][] bidenReference() throws IOException { return reference(BIDEN_LANDMARKS); }

    static InterleavedU8 image(String resource) throws IOException {
        try (InputStream in = EmbeddedData.open(resource)) {
            return ImageFiles.read(in, resource);
        }
    }

    /** MediaPipe's 478 landmarks: x, y, z per point. */
    static double[][] reference(String resource) throws IOException {
        try (InputStream in = EmbeddedData.open(resource)) {
            JsonNode a = new ObjectMapper().readTree(in).get("landmarks_xyz");
            double[][] out = new double[a.size()][3];
            for (int i = 0; i < out.length; i++) for (int k = 0; k < 3; k++) out[i][k] = a.get(i).get(k).doubleValue();
            return out;
        }
    }
}
