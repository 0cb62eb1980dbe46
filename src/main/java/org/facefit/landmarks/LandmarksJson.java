package org.facefit.landmarks;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.facefit.files.AtomicFiles;

/**
 * The landmarks file ({@code ./facefit landmarks --out L.json}; docs/landmarks-suggest.md): the image
 * size, whether a face was found, its box, score and presence, the 478 landmarks (x, y, z in photo
 * pixels), the suggested FaceFit points with their confidence, and the other faces' boxes.
 */
public final class LandmarksJson {
    public static final String FORMAT = "facefit-landmarks";
    public static final int VERSION = 1;

    private LandmarksJson() {
    }

    public static ObjectNode toJson(String image, LandmarkResult r, List<SuggestedPoint> points) {
        ObjectMapper m = new ObjectMapper();
        ObjectNode root = m.createObjectNode();
        root.put("format", FORMAT);
        root.put("version", VERSION);
        root.put("image", image);
        root.put("width", r.width());
        root.put("height", r.height());
        root.put("found", r.found());
        if (!r.found()) root.put("message", LandmarkResult.NO_FACE);
        r.face().ifPresent(f -> {
            ObjectNode face = root.putObject("face");
            box(face, f.detection());
            face.put("presence", round(f.presence(), 4));
            ArrayNode lm = face.putArray("landmarks_xyz");
            for (int i = 0; i < FaceLandmarks.POINTS; i++) {
                lm.addArray().add(round(f.x(i), 2)).add(round(f.y(i), 2)).add(round(f.z(i), 2));
            }
        });
        ArrayNode pts = root.putArray("points");
        for (SuggestedPoint p : points) {
            ObjectNode o = pts.addObject();
            o.put("name", p.name());
            o.putArray("texture").add(round(p.x(), 2)).add(round(p.y(), 2));
            o.put("confidence", round(p.confidence(), 3));
        }
        ArrayNode others = root.putArray("otherFaces");
        for (Detection d : r.others()) box(others.addObject(), d);
        return root;
    }

    public static void write(Path file, String image, LandmarkResult r, List<SuggestedPoint> points) throws IOException {
        byte[] bytes = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValueAsBytes(toJson(image, r, points));
        AtomicFiles.write(file, bytes, false);
    }

    private static void box(ObjectNode o, Detection d) {
        o.putArray("box").add(round(d.x0(), 2)).add(round(d.y0(), 2)).add(round(d.width(), 2)).add(round(d.height(), 2));
        o.put("score", round(d.score(), 4));
    }

    private static double round(double v, int digits) {
        double s = Math.pow(10, digits);
        return Math.round(v * s) / s;
    }
}
