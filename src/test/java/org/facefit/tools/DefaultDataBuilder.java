package org.facefit.tools;

import static org.facefit.tools.Chains.arc;
import static org.facefit.tools.Chains.atFraction;
import static org.facefit.tools.Chains.concat;
import static org.facefit.tools.Chains.reverse;
import static org.facefit.tools.Chains.reversePolyline;
import static org.facefit.tools.Chains.rotateTo;
import static org.facefit.tools.Chains.sq;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.facefit.correspond.ContourPath;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;

/**
 * Builds the checked landmark file of the embedded head and the embedded default project, and
 * renders the check images (docs/landmarks.md says how and why). Run from the repository root:
 * {@code DefaultDataBuilder} (writes into src/main/resources and docs/images).
 */
public final class DefaultDataBuilder {
    static final Path RES = Path.of("src/main/resources/org/facefit/data");
    static final Path IMAGES = Path.of("docs/images");
    /** Face-border vertices must face the camera at least this much (normal z) … */
    static final double BORDER_MIN_NORMAL_Z = 0.2;
    /** … and lie in front of the ears (z in decimetres; the front of the ear is near z = 0.65). */
    static final double BORDER_MIN_Z = 0.8;

    private final Mesh head = EmbeddedData.genericHead();
    private final MeshTopology topo = MeshTopology.of(head);
    private final double[][] photo;
    private final JsonNode regions;

    DefaultDataBuilder() throws Exception {
        ObjectMapper om = new ObjectMapper();
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_LANDMARKS)) {
            JsonNode a = om.readTree(in).get("landmarks_xyz");
            photo = new double[a.size()][];
            for (int i = 0; i < a.size(); i++) photo[i] = new double[] {a.get(i).get(0).doubleValue(), a.get(i).get(1).doubleValue()};
        }
        try (InputStream in = EmbeddedData.open(EmbeddedData.MEDIAPIPE_REGIONS)) {
            regions = om.readTree(in).get("meshAnnotations");
        }
    }

    public static void main(String[] args) throws Exception {
        new DefaultDataBuilder().run();
    }

    /** The vertex at the mirror image (x → -x) of vertex v. */
    int mirror(int v) {
        int best = -1;
        double bd = Double.POSITIVE_INFINITY;
        for (int u = 0; u < head.vertexCount(); u++) {
            double dx = head.x(u) + head.x(v), dy = head.y(u) - head.y(v), dz = head.z(u) - head.z(v);
            double d = dx * dx + dy * dy + dz * dz;
            if (d < bd) { bd = d; best = u; }
        }
        if (bd > 1e-8) throw new IllegalStateException("vertex " + v + " has no mirror vertex");
        return best;
    }

    /** The checked landmarks (docs/landmarks.md): right side chosen, left side mirrored. */
    Map<String, Integer> landmarks() {
        Map<String, Integer> r = new LinkedHashMap<>();
        r.put("g", 237);
        r.put("n", 132);
        r.put("prn", 297);
        r.put("sn", 989);
        r.put("ls", 466);
        r.put("sto_upper", 537);
        r.put("sto_lower", 540);
        r.put("li", 495);
        r.put("sl", 554);
        r.put("pg", 1057);
        r.put("gn", 1120);
        r.put("me", 577);
        Map<String, Integer> right = new LinkedHashMap<>();
        right.put("en", 871);
        right.put("ex", 857);
        right.put("ps", 848);
        right.put("pi", 862);
        right.put("al", 337);
        right.put("ch", 527);
        for (Map.Entry<String, Integer> e : right.entrySet()) {
            r.put(e.getKey() + "_r", e.getValue());
            r.put(e.getKey() + "_l", mirror(e.getValue()));
        }
        return r;
    }

    int[] loopContaining(int v) {
        for (int[] lp : topo.boundaryLoops()) for (int u : lp) if (u == v) return lp;
        throw new IllegalStateException("vertex " + v + " is on no boundary loop");
    }

    double[] photoPoint(int i) { return photo[i]; }

    int[] ints(JsonNode a) {
        int[] out = new int[a.size()];
        for (int i = 0; i < out.length; i++) out[i] = a.get(i).intValue();
        return out;
    }

    /** A 2D polyline of MediaPipe points. */
    double[][] photoPolyline(int[] ids) {
        double[][] p = new double[ids.length][];
        for (int i = 0; i < ids.length; i++) p[i] = photo[ids[i]];
        return p;
    }

    /** 3D arc-length fraction of each vertex of an open chain. */
    double[] fractions(int[] chain) {
        double[] s = new double[chain.length];
        for (int i = 1; i < chain.length; i++) {
            int a = chain[i - 1], b = chain[i];
            s[i] = s[i - 1] + Math.sqrt(sq(head.x(a) - head.x(b)) + sq(head.y(a) - head.y(b)) + sq(head.z(a) - head.z(b)));
        }
        for (int i = 0; i < s.length; i++) s[i] /= s[s.length - 1];
        return s;
    }

    /** One chosen correspondence. */
    record Pick(String name, int vertex, double[] texture) { }

    /**
     * Feature points along one lid/lip from corner A to corner B: the corners excluded, the mesh chain
     * vertices nearest the fractions k/(n+1), each with the photo point at the same arc-length fraction
     * of the photo polyline from A to B.
     */
    List<Pick> alongChain(int[] meshChain, double[][] photoChain, int n, String prefix) {
        double[] f = fractions(meshChain);
        List<Pick> out = new ArrayList<>();
        int last = 0;
        for (int k = 1; k <= n; k++) {
            double want = (double) k / (n + 1);
            int best = -1;
            for (int i = last + 1; i < meshChain.length - 1; i++) {
                if (best < 0 || Math.abs(f[i] - want) < Math.abs(f[best] - want)) best = i;
            }
            last = best;
            out.add(new Pick(prefix + k, meshChain[best], atFraction(photoChain, f[best])));
        }
        return out;
    }

    /** Correspondences of one eye, in the mesh loop's order starting at the inner corner. */
    List<Pick> eye(String side, int en, int ex, String mpSide) {
        int[] loop = rotateTo(loopContaining(en), en);
        int[] first = arc(loop, en, ex);
        int[] second = arc(loop, ex, en);
        double[][] upper = photoPolyline(concat(ints(regions.get(mpSide + "EyeLower0")).length > 0 ? innerCorner(mpSide) : 0,
                reverse(ints(regions.get(mpSide + "EyeUpper0"))), outerCorner(mpSide)));
        double[][] lower = photoPolyline(reverse(ints(regions.get(mpSide + "EyeLower0"))));
        // which mesh arc is the upper lid? the one with the higher mean y
        boolean firstIsUpper = meanY(first) > meanY(second);
        List<Pick> out = new ArrayList<>();
        out.add(new Pick("en_" + side, en, photo[innerCorner(mpSide)]));
        out.addAll(alongChain(first, firstIsUpper ? upper : lower, 4, "eye_" + side + (firstIsUpper ? "_upper_" : "_lower_")));
        out.add(new Pick("ex_" + side, ex, photo[outerCorner(mpSide)]));
        double[][] back = reversePolyline(firstIsUpper ? lower : upper);
        out.addAll(alongChain(second, back, 4, "eye_" + side + (firstIsUpper ? "_lower_" : "_upper_")));
        return out;
    }

    /** MediaPipe corner ids: Lower0 runs outer corner → inner corner. */
    int innerCorner(String mpSide) { int[] l = ints(regions.get(mpSide + "EyeLower0")); return l[l.length - 1]; }
    int outerCorner(String mpSide) { return ints(regions.get(mpSide + "EyeLower0"))[0]; }

    double meanY(int[] chain) {
        double s = 0;
        for (int v : chain) s += head.y(v);
        return s / chain.length;
    }

    /** Correspondences of the mouth opening (inner lip line), in loop order from the right corner. */
    List<Pick> mouth(int chR, int chL) {
        int[] loop = rotateTo(loopContaining(chR), chR);
        int[] first = arc(loop, chR, chL);
        int[] second = arc(loop, chL, chR);
        int[] upperIds = ints(regions.get("lipsUpperInner"));
        int[] lowerIds = ints(regions.get("lipsLowerInner")); // 78 … 308, corners included
        int cornerR = lowerIds[0], cornerL = lowerIds[lowerIds.length - 1];
        double[][] upper = photoPolyline(concat(cornerR, upperIds, cornerL));
        double[][] lower = photoPolyline(lowerIds);
        boolean firstIsUpper = meanY(first) > meanY(second);
        List<Pick> out = new ArrayList<>();
        out.add(new Pick("ch_r", chR, photo[cornerR]));
        out.addAll(alongChain(first, firstIsUpper ? upper : lower, 6, firstIsUpper ? "mouth_upper_" : "mouth_lower_"));
        out.add(new Pick("ch_l", chL, photo[cornerL]));
        out.addAll(alongChain(second, reversePolyline(firstIsUpper ? lower : upper), 6, firstIsUpper ? "mouth_lower_" : "mouth_upper_"));
        return out;
    }

    /**
     * Face border: the MediaPipe silhouette points, carried into the head's front view by the 2D
     * similarity that best maps eye corners, mouth corners and the nose tip of the photo onto those
     * of the head, each snapped to the nearest head vertex that faces the camera and lies in front of
     * the ears. Returns the picks in silhouette order.
     */
    List<Pick> faceBorder(Map<String, Integer> lm) {
        int[][] pairs = {{33, lm.get("ex_r")}, {133, lm.get("en_r")}, {263, lm.get("ex_l")}, {362, lm.get("en_l")},
            {61, lm.get("ch_r")}, {291, lm.get("ch_l")}, {4, lm.get("prn")}};
        double[][] p = new double[pairs.length][], q = new double[pairs.length][];
        double[] mp = new double[2], mq = new double[2];
        for (int i = 0; i < pairs.length; i++) {
            p[i] = new double[] {photo[pairs[i][0]][0], -photo[pairs[i][0]][1]};
            q[i] = new double[] {head.x(pairs[i][1]), head.y(pairs[i][1])};
            mp[0] += p[i][0] / pairs.length; mp[1] += p[i][1] / pairs.length;
            mq[0] += q[i][0] / pairs.length; mq[1] += q[i][1] / pairs.length;
        }
        double sa = 0, sb = 0, pp = 0;
        for (int i = 0; i < pairs.length; i++) {
            double px = p[i][0] - mp[0], py = p[i][1] - mp[1], qx = q[i][0] - mq[0], qy = q[i][1] - mq[1];
            sa += px * qx + py * qy;
            sb += px * qy - py * qx;
            pp += px * px + py * py;
        }
        double a = sa / pp, b = sb / pp;
        double[] nz = vertexNormalZ();
        HeadViews front = new HeadViews(head, HeadViews.View.FRONT, 1200, 1200, 0, 7.25, 1.25);
        int[] sil = ints(regions.get("silhouette"));
        List<Pick> out = new ArrayList<>();
        for (int k = 0; k < sil.length; k++) {
            if (!(k % 2 == 0 || k == 3 || k == 33 || k == 13 || k == 23 || k == 15 || k == 21)) continue;
            double px = photo[sil[k]][0] - mp[0], py = -photo[sil[k]][1] - mp[1];
            double tx = mq[0] + a * px - b * py, ty = mq[1] + b * px + a * py;
            int best = -1;
            double bd = Double.POSITIVE_INFINITY;
            for (int v = 0; v < head.vertexCount(); v++) {
                if (nz[v] < BORDER_MIN_NORMAL_Z || head.z(v) < BORDER_MIN_Z || !front.visible(v) || topo.isBoundaryVertex(v)) continue;
                double d = sq(head.x(v) - tx) + sq(head.y(v) - ty);
                if (d < bd) { bd = d; best = v; }
            }
            int finalBest = best;
            if (out.stream().anyMatch(x -> x.vertex() == finalBest)) continue;
            out.add(new Pick("face_border_mp" + sil[k], best, photo[sil[k]]));
        }
        out = removeSpikes(out);
        System.out.printf("photo→head front similarity: scale %.5f dm/px, rotation %.2f°%n", Math.hypot(a, b), Math.toDegrees(Math.atan2(b, a)));
        return out;
    }

    /** A face-border vertex may move this far (dm) onto the path between its neighbours. */
    static final double SPIKE_MOVE_MAX = 0.08;

    /**
     * One smoothing pass: where a pick is off the shortest path between its two neighbours (a spike of
     * the edge-graph contour), it moves to the nearest vertex of that path if that is within
     * {@link #SPIKE_MOVE_MAX}; its photo point stays.
     */
    List<Pick> removeSpikes(List<Pick> in) {
        List<Pick> out = new ArrayList<>(in);
        int n = out.size();
        for (int i = 0; i < n; i++) {
            int prev = out.get((i + n - 1) % n).vertex(), next = out.get((i + 1) % n).vertex(), v = out.get(i).vertex();
            int[] path = ContourPath.shortestPath(head, topo, prev, next);
            int best = -1;
            double bd = Double.POSITIVE_INFINITY;
            for (int k = 1; k < path.length - 1; k++) {
                int u = path[k];
                double d = Math.sqrt(sq(head.x(u) - head.x(v)) + sq(head.y(u) - head.y(v)) + sq(head.z(u) - head.z(v)));
                if (d < bd) { bd = d; best = u; }
            }
            if (best >= 0 && bd > 0 && bd <= SPIKE_MOVE_MAX) {
                int b = best;
                if (out.stream().noneMatch(x -> x.vertex() == b)) {
                    System.out.printf("face border %s: vertex %d -> %d (%.3f dm onto its neighbours' path)%n", out.get(i).name(), v, best, bd);
                    out.set(i, new Pick(out.get(i).name(), best, out.get(i).texture()));
                }
            }
        }
        return out;
    }

    double[] vertexNormalZ() {
        double[] n = new double[3 * head.vertexCount()];
        for (int t = 0; t < head.triangleCount(); t++) {
            int i = head.vertex(t, 0), j = head.vertex(t, 1), k = head.vertex(t, 2);
            double ux = head.x(j) - head.x(i), uy = head.y(j) - head.y(i), uz = head.z(j) - head.z(i);
            double vx = head.x(k) - head.x(i), vy = head.y(k) - head.y(i), vz = head.z(k) - head.z(i);
            double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
            for (int v : new int[] {i, j, k}) { n[3 * v] += cx; n[3 * v + 1] += cy; n[3 * v + 2] += cz; }
        }
        double[] z = new double[head.vertexCount()];
        for (int v = 0; v < z.length; v++) {
            double l = Math.sqrt(sq(n[3 * v]) + sq(n[3 * v + 1]) + sq(n[3 * v + 2]));
            z[v] = l > 0 ? n[3 * v + 2] / l : 0;
        }
        return z;
    }

    void run() throws Exception {
        Map<String, Integer> lm = landmarks();
        List<Pick> mouth = mouth(lm.get("ch_r"), lm.get("ch_l"));
        List<Pick> rightEye = eye("r", lm.get("en_r"), lm.get("ex_r"), "right");
        List<Pick> leftEye = eye("l", lm.get("en_l"), lm.get("ex_l"), "left");
        List<Pick> border = faceBorder(lm);
        int[] borderVerts = border.stream().mapToInt(Pick::vertex).toArray();
        ContourPath borderPath = ContourPath.throughVertices(head, topo, borderVerts, true);

        Map<String, int[]> contours = new LinkedHashMap<>();
        contours.put("MOUTH_INNER", rotateTo(loopContaining(lm.get("ch_r")), lm.get("ch_r")));
        contours.put("RIGHT_EYE", rotateTo(loopContaining(lm.get("en_r")), lm.get("en_r")));
        contours.put("LEFT_EYE", rotateTo(loopContaining(lm.get("en_l")), lm.get("en_l")));
        contours.put("FACE_BORDER", borderPath.vertices());

        ObjectMapper om = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        ObjectNode root = om.createObjectNode();
        root.put("format", "facefit-landmarks");
        root.put("version", 1);
        root.put("mesh", Project.EMBEDDED_HEAD);
        root.put("note", "Checked by eye (docs/landmarks.md). Vertex ids of hm08_head_only.obj (0-based). "
                + "+x = character's left; _l/_r = character's left/right. Contours are vertex loops, closed, "
                + "running clockwise seen from the front.");
        ObjectNode l = root.putObject("landmarks");
        lm.forEach(l::put);
        ObjectNode cs = root.putObject("contours");
        for (Map.Entry<String, int[]> e : contours.entrySet()) {
            ObjectNode c = cs.putObject(e.getKey());
            c.put("closed", true);
            ArrayNode a = c.putArray("vertices");
            for (int v : e.getValue()) a.add(v);
        }
        om.writeValue(RES.resolve("head/landmarks.json").toFile(), root);

        Project p = Project.empty();
        Map<FeatureContour.Name, List<Pick>> groups = new LinkedHashMap<>();
        groups.put(FeatureContour.Name.MOUTH_INNER, mouth);
        groups.put(FeatureContour.Name.RIGHT_EYE, rightEye);
        groups.put(FeatureContour.Name.LEFT_EYE, leftEye);
        groups.put(FeatureContour.Name.FACE_BORDER, border);
        for (Map.Entry<FeatureContour.Name, List<Pick>> g : groups.entrySet()) {
            List<Integer> ids = new ArrayList<>();
            for (Pick k : g.getValue()) {
                double tx = Math.round(k.texture()[0] * 100) / 100.0, ty = Math.round(k.texture()[1] * 100) / 100.0;
                ids.add(p.correspondences().add(SurfacePoint.ofVertex(k.vertex()), new TexturePoint(tx, ty), k.name()).id());
            }
            p.setContour(new FeatureContour(g.getKey(), true, ids));
        }
        ProjectIO.write(p, RES.resolve("default-project.json"));

        Files.createDirectories(IMAGES);
        DefaultDataImages.headViews(head, contours, lm, groups, border, borderPath.vertices());
        DefaultDataImages.photoOverlay(p, IMAGES.resolve("default-project-texture.png"));
        System.out.println("mouth " + mouth.size() + ", right eye " + rightEye.size() + ", left eye " + leftEye.size() + ", border " + border.size()
                + " (path " + borderPath.size() + " vertices)");
    }
}
