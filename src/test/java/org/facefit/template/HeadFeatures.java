package org.facefit.template;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.curve.CurveFrame;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.joml.Vector3d;

/** The generic head's mouth and eye contours (boundary loops at the heuristic landmarks), fitted. */
public final class HeadFeatures {
    public static final Vector3d UP = new Vector3d(0, 1, 0), OUT = new Vector3d(0, 0, 1);

    /** A fitted template and its contour vertices per curve. */
    public record Feature(FeatureTemplate template, Map<String, int[]> contour, TemplateFitter.Result fit) {}

    private HeadFeatures() {
    }

    /** Landmark name → vertex id of the embedded head (hm08 head-only indices). */
    public static int landmark(String name) {
        try (InputStream in = EmbeddedData.open(EmbeddedData.HEAD_LANDMARKS_HEURISTIC)) {
            JsonNode n = new ObjectMapper().readTree(in).get("landmarks_head_only_idx").get(name);
            if (n == null) throw new IllegalArgumentException("no landmark " + name);
            return n.asInt();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The open mouth: middle1 = upper half of the mouth opening, middle2 = lower half; x from ch_r to ch_l. */
    public static Feature mouth(Mesh mesh, MeshTopology topo) {
        int right = landmark("ch_r"), left = landmark("ch_l");
        TemplateFitter.Halves h = TemplateFitter.splitBoundaryLoop(mesh, topo, right, left, UP);
        Map<String, int[]> contour = new LinkedHashMap<>();
        contour.put(MouthTemplate.MIDDLE1, h.upper());
        contour.put(MouthTemplate.MIDDLE2, h.lower());
        MouthTemplate t = new MouthTemplate(CurveFrame.IDENTITY, 1);
        TemplateFitter.Result r = new TemplateFitter().fit(t, points(mesh, contour),
                point(mesh, right), point(mesh, left), OUT);
        return new Feature(t, contour, r);
    }

    /** The character's right eye ("r") or left eye ("l"); x runs along the head's +x. */
    public static Feature eye(Mesh mesh, MeshTopology topo, String side) {
        int en = landmark("en_" + side), ex = landmark("ex_" + side);
        int a = mesh.x(en) < mesh.x(ex) ? en : ex, b = a == en ? ex : en;
        TemplateFitter.Halves h = TemplateFitter.splitBoundaryLoop(mesh, topo, a, b, UP);
        Map<String, int[]> contour = new LinkedHashMap<>();
        contour.put(EyeTemplate.UPPER, h.upper());
        contour.put(EyeTemplate.LOWER, h.lower());
        EyeTemplate t = new EyeTemplate(CurveFrame.IDENTITY, 1);
        TemplateFitter.Result r = new TemplateFitter().fit(t, points(mesh, contour), point(mesh, a), point(mesh, b), OUT);
        return new Feature(t, contour, r);
    }

    static Map<String, double[]> points(Mesh mesh, Map<String, int[]> contour) {
        Map<String, double[]> out = new LinkedHashMap<>();
        contour.forEach((k, v) -> out.put(k, TemplateFitter.points(mesh, v)));
        return out;
    }

    static double[] point(Mesh mesh, int v) {
        return new double[] {mesh.x(v), mesh.y(v), mesh.z(v)};
    }
}
