package org.facefit.tools;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import org.facefit.correspond.ContourPath;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.HeadLandmarks;
import org.facefit.data.EmbeddedData;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.Modifier;
import org.facefit.facespace.MorphTarget;
import org.facefit.facespace.TargetLibrary;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * Builds the reference face file (src/main/resources/org/facefit/data/facespace/reference.json) and
 * its check images (docs/images/facespace-*.png), as docs/facespace.md describes: landmarks chosen
 * on the right and mirrored, eyebrows and outer lip lines carried from the embedded portrait's
 * MediaPipe landmarks, regions from the MakeHuman targets' supports.
 */
public final class ReferenceFaceBuilder {
    static final Path OUT = Path.of("src/main/resources/org/facefit/data/facespace/reference.json");
    static final Path IMAGES = Path.of("docs/images");
    /** Vertices this many edge rings from the face border loop form the FACE_BORDER region. */
    static final int BORDER_RINGS = 1;
    /** Outside the face border a vertex joins a region only when that region's targets move it this much (relative). */
    static final double OUTSIDE_MIN_SCORE = 0.15;

    private final Mesh head = EmbeddedData.genericHead();
    private final MeshTopology topo = MeshTopology.of(head);
    private final HeadLandmarks checked = HeadLandmarks.embedded();
    private final double[][] photo;
    private final JsonNode regions;
    private final int[][] quadNeighbours;
    private double[] sim;
    private HeadViews frontView;

    ReferenceFaceBuilder() throws Exception {
        quadNeighbours = VertexRings.quadGraph(head);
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
        new ReferenceFaceBuilder().run();
    }

    void run() throws Exception {
        Map<String, Integer> lm = landmarks();
        EnumMap<ContourCurve, int[]> curves = curves(lm);
        EnumMap<FaceRegion, int[]> regs = regions(curves);
        ObjectMapper om = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        ObjectNode root = om.createObjectNode();
        root.put("format", "facefit-reference-face");
        root.put("version", 1);
        root.put("mesh", "embedded:generic-head");
        root.put("note", "Built by org.facefit.tools.ReferenceFaceBuilder, checked by eye (docs/facespace.md). Vertex ids of "
                + "hm08_head_only.obj (0-based); _l/_r = the character's left (+x) / right.");
        ObjectNode l = root.putObject("landmarks");
        lm.forEach(l::put);
        ObjectNode c = root.putObject("curves");
        for (Map.Entry<ContourCurve, int[]> e : curves.entrySet()) {
            ObjectNode o = c.putObject(e.getKey().name());
            o.put("closed", e.getKey().closed());
            ArrayNode a = o.putArray("vertices");
            for (int v : e.getValue()) a.add(v);
        }
        ObjectNode r = root.putObject("regions");
        for (Map.Entry<FaceRegion, int[]> e : regs.entrySet()) {
            ArrayNode a = r.putArray(e.getKey().name());
            for (int v : e.getValue()) a.add(v);
        }
        Files.createDirectories(OUT.getParent());
        om.writeValue(OUT.toFile(), root);
        for (ContourCurve k : curves.keySet()) System.out.println(k + ": " + curves.get(k).length + " vertices");
        for (FaceRegion k : regs.keySet()) System.out.println(k + ": " + regs.get(k).length + " vertices");
        ReferenceFaceImages.write(head, lm, curves, regs);
    }

    /** The Farkas landmarks: the checked ones of landmarks.json renamed to Farkas codes, and new ones. */
    Map<String, Integer> landmarks() {
        Map<String, Integer> in = checked.all();
        Map<String, Integer> r = new LinkedHashMap<>();
        r.put("tr", 756);
        r.put("g", in.get("g"));
        r.put("n", in.get("n"));
        r.put("se", in.get("n"));
        r.put("prn", in.get("prn"));
        r.put("c", 343);
        r.put("sn", in.get("sn"));
        r.put("ls", in.get("ls"));
        r.put("sts", in.get("sto_upper"));
        r.put("sto", in.get("sto_upper"));
        r.put("sti", in.get("sto_lower"));
        r.put("li", in.get("li"));
        r.put("sl", in.get("sl"));
        r.put("pg", in.get("pg"));
        r.put("gn", in.get("gn"));
        r.put("me", in.get("me"));
        Map<String, Integer> right = new LinkedHashMap<>();
        for (String k : List.of("en", "ex", "ps", "pi", "al", "ch")) right.put(k, in.get(k + "_r"));
        right.put("ft", 1124);
        right.put("zy", 1074);
        right.put("go", 571);
        right.put("ac", 1031);
        right.put("sbal", 1231);
        right.put("cph", 460);
        for (Map.Entry<String, Integer> e : right.entrySet()) {
            r.put(e.getKey() + "_r", e.getValue());
            r.put(e.getKey() + "_l", mirror(e.getValue()));
        }
        return r;
    }

    EnumMap<ContourCurve, int[]> curves(Map<String, Integer> lm) {
        EnumMap<ContourCurve, int[]> c = new EnumMap<>(ContourCurve.class);
        c.put(ContourCurve.LEFT_EYE, checked.contour(FeatureContour.Name.LEFT_EYE).orElseThrow());
        c.put(ContourCurve.RIGHT_EYE, checked.contour(FeatureContour.Name.RIGHT_EYE).orElseThrow());
        int[] browR = browCentreLine();
        c.put(ContourCurve.RIGHT_EYEBROW, browR);
        c.put(ContourCurve.LEFT_EYEBROW, Arrays.stream(browR).map(this::mirror).toArray());
        c.put(ContourCurve.NOSE, chain(lm, "al_r", "ac_r", "sbal_r", "sn", "sbal_l", "ac_l", "al_l"));
        int[] mouth = checked.contour(FeatureContour.Name.MOUTH_INNER).orElseThrow();
        c.put(ContourCurve.UPPER_LIP, lip(mouth, lm.get("ch_r"), lm.get("ls"), lm.get("ch_l"), true));
        c.put(ContourCurve.LOWER_LIP, lip(mouth, lm.get("ch_r"), lm.get("li"), lm.get("ch_l"), false));
        c.put(ContourCurve.FACE_BORDER, checked.contour(FeatureContour.Name.FACE_BORDER).orElseThrow());
        return c;
    }



    /**
     * A chain along one quad ring round a loop: the ring-k vertices on one side of the line through
     * the loop's two given ends, ordered from end a to end b by their angle round the loop's centre.
     */
    int[] ringArc(int[] loop, int k, int endA, int endB, boolean above) {
        int[] d = VertexRings.distances(quadNeighbours, loop);
        double cx = 0, cy = 0;
        for (int v : loop) { cx += head.x(v) / loop.length; cy += head.y(v) / loop.length; }
        double ax = head.x(endA), ay = head.y(endA), bx = head.x(endB), by = head.y(endB);
        List<double[]> pts = new ArrayList<>();
        for (int v = 0; v < head.vertexCount(); v++) {
            if (d[v] != k || head.z(v) < 0.8) continue;
            double side = (bx - ax) * (head.y(v) - ay) - (by - ay) * (head.x(v) - ax);
            if ((side * (bx - ax) > 0) != above) continue;
            pts.add(new double[] {Math.atan2(head.y(v) - cy, head.x(v) - cx), v});
        }
        pts.sort((p, q) -> Double.compare(p[0], q[0]));
        int[] r = pts.stream().mapToInt(p -> (int) p[1]).toArray();
        if (head.x(r[0]) > head.x(r[r.length - 1]) != head.x(endA) > head.x(endB)) {
            for (int i = 0; i < r.length / 2; i++) { int t = r[i]; r[i] = r[r.length - 1 - i]; r[r.length - 1 - i] = t; }
        }
        return r;
    }

    int[] chain(Map<String, Integer> lm, String... codes) {
        int[] w = Arrays.stream(codes).mapToInt(lm::get).toArray();
        return paths(w);
    }

    int[] paths(int[] waypoints) {
        List<Integer> out = new ArrayList<>();
        out.add(waypoints[0]);
        for (int i = 1; i < waypoints.length; i++) {
            int[] p = ContourPath.shortestPath(head, topo, waypoints[i - 1], waypoints[i]);
            for (int k = 1; k < p.length; k++) out.add(p[k]);
        }
        return out.stream().mapToInt(Integer::intValue).toArray();
    }

    /**
     * The right eyebrow: the quad ring round the right eye opening, above the eye, that passes
     * nearest the midpoints of MediaPipe's upper and lower brow lines carried to the head, trimmed to
     * the brow's medial and lateral ends; medial to lateral.
     */
    int[] browCentreLine() {
        double[][] upper = polyline(ints(regions.get("rightEyebrowUpper"))), lower = polyline(ints(regions.get("rightEyebrowLower")));
        int n = 9;
        double[][] mid = new double[n][];
        for (int k = 0; k < n; k++) {
            double f = (double) k / (n - 1);
            double[] a = Chains.atFraction(upper, f), b = Chains.atFraction(lower, f);
            mid[k] = new double[] {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
        }
        int[] eye = checked.contour(FeatureContour.Name.RIGHT_EYE).orElseThrow();
        int en = checked.vertex("en_r"), ex = checked.vertex("ex_r");
        int[] best = null;
        double bestCost = Double.POSITIVE_INFINITY;
        for (int k = 2; k <= 14; k++) {
            int[] arc = ringArc(eye, k, en, ex, true);
            double cost = 0;
            for (double[] m : mid) {
                double dm = Double.POSITIVE_INFINITY;
                for (int v : arc) dm = Math.min(dm, Chains.sq(head.x(v) - m[0]) + Chains.sq(head.y(v) - m[1]));
                cost += Math.sqrt(dm);
            }
            if (cost < bestCost) { bestCost = cost; best = arc; }
        }
        double medial = Math.max(mid[0][0], mid[n - 1][0]), lateral = Math.min(mid[0][0], mid[n - 1][0]);
        int[] trimmed = Arrays.stream(best).filter(v -> head.x(v) <= medial + 0.01 && head.x(v) >= lateral - 0.01).toArray();
        System.out.printf("brow: ring mean distance %.3f dm to the MediaPipe brow, %d vertices%n", bestCost / n, trimmed.length);
        return trimmed;
    }

    /**
     * An outer lip line: the quad ring round the mouth opening through the midline vertex (ls or li),
     * on its side of the corners, joined to both corners by shortest edge paths.
     */
    int[] lip(int[] mouth, int chR, int mid, int chL, boolean upper) {
        int k = VertexRings.distances(quadNeighbours, mouth)[mid];
        int[] arc = ringArc(mouth, k, chR, chL, upper);
        List<Integer> w = new ArrayList<>();
        w.add(chR);
        for (int v : arc) w.add(v);
        w.add(chL);
        int[] path = paths(w.stream().mapToInt(Integer::intValue).toArray());
        if (Arrays.stream(path).noneMatch(v -> v == mid)) throw new IllegalStateException("lip line misses vertex " + mid);
        return path;
    }

    double[][] polyline(int[] ids) {
        double[][] p = new double[ids.length][];
        for (int i = 0; i < ids.length; i++) p[i] = toHead(photo[ids[i]]);
        return p;
    }

    /** Photo pixel → head front-view (x, y), by the similarity of DefaultDataBuilder.faceBorder. */
    double[] toHead(double[] px) {
        if (sim == null) {
            Map<String, Integer> lm = checked.all();
            int[][] pairs = {{33, lm.get("ex_r")}, {133, lm.get("en_r")}, {263, lm.get("ex_l")}, {362, lm.get("en_l")},
                {61, lm.get("ch_r")}, {291, lm.get("ch_l")}, {4, lm.get("prn")}};
            double[] mp = new double[2], mq = new double[2];
            int n = pairs.length;
            for (int[] pr : pairs) {
                mp[0] += photo[pr[0]][0] / n; mp[1] += -photo[pr[0]][1] / n;
                mq[0] += head.x(pr[1]) / n; mq[1] += head.y(pr[1]) / n;
            }
            double sa = 0, sb = 0, pp = 0;
            for (int[] pr : pairs) {
                double px0 = photo[pr[0]][0] - mp[0], py0 = -photo[pr[0]][1] - mp[1];
                double qx = head.x(pr[1]) - mq[0], qy = head.y(pr[1]) - mq[1];
                sa += px0 * qx + py0 * qy;
                sb += px0 * qy - py0 * qx;
                pp += px0 * px0 + py0 * py0;
            }
            sim = new double[] {sa / pp, sb / pp, mp[0], mp[1], mq[0], mq[1]};
        }
        double x = px[0] - sim[2], y = -px[1] - sim[3];
        return new double[] {sim[4] + sim[0] * x - sim[1] * y, sim[5] + sim[1] * x + sim[0] * y};
    }

    /** The front-facing, visible, non-boundary vertex nearest (x, y) in the front view. */
    int snap(double x, double y) {
        HeadViews front = front();
        int best = -1;
        double bd = Double.POSITIVE_INFINITY;
        for (int v = 0; v < head.vertexCount(); v++) {
            if (head.z(v) < 0.8 || !front.visible(v) || topo.isBoundaryVertex(v)) continue;
            double d = Chains.sq(head.x(v) - x) + Chains.sq(head.y(v) - y);
            if (d < bd) { bd = d; best = v; }
        }
        return best;
    }

    HeadViews front() {
        if (frontView == null) frontView = new HeadViews(head, HeadViews.View.FRONT, 1200, 1200, 0, 7.25, 1.25);
        return frontView;
    }

    /**
     * Regions: each vertex inside the face border goes to the region whose MakeHuman targets move it
     * most (each group's summed displacement normalised by its largest), the band of {@link #BORDER_RINGS}
     * rings round the face border to FACE_BORDER, and every curve's vertices to the curve's region.
     */
    EnumMap<FaceRegion, int[]> regions(EnumMap<ContourCurve, int[]> curves) throws Exception {
        TargetLibrary lib = TargetLibrary.embedded();
        Map<String, FaceRegion> byGroup = Map.of("eyes", FaceRegion.EYES, "eyebrows", FaceRegion.EYEBROWS, "nose", FaceRegion.NOSE,
                "mouth", FaceRegion.MOUTH, "cheek", FaceRegion.CHEEKS, "forehead", FaceRegion.FOREHEAD, "chin", FaceRegion.CHIN);
        int nv = head.vertexCount();
        EnumMap<FaceRegion, double[]> score = new EnumMap<>(FaceRegion.class);
        for (Modifier m : lib.modifiers()) {
            FaceRegion r = byGroup.get(m.group());
            if (r == null) continue;
            double[] s = score.computeIfAbsent(r, k -> new double[nv]);
            for (MorphTarget t : m.isPair() ? List.of(m.low(), m.high()) : List.of(m.high())) {
                for (int i = 0; i < t.size(); i++) s[t.vertex(i)] += t.magnitude(i);
            }
        }
        for (double[] s : score.values()) {
            double max = Arrays.stream(s).max().orElse(1);
            for (int i = 0; i < nv; i++) s[i] /= max;
        }
        boolean[] inside = VertexRings.reachable(topo, checked.vertex("prn"), curves.get(ContourCurve.FACE_BORDER));
        int[] ring = VertexRings.distances(topo, curves.get(ContourCurve.FACE_BORDER));
        FaceRegion[] label = new FaceRegion[nv];
        for (int v = 0; v < nv; v++) {
            if (ring[v] <= BORDER_RINGS) {
                label[v] = FaceRegion.FACE_BORDER;
                continue;
            }
            double best = 0;
            FaceRegion arg = null;
            for (Map.Entry<FaceRegion, double[]> e : score.entrySet()) {
                if (e.getValue()[v] > best) { best = e.getValue()[v]; arg = e.getKey(); }
            }
            if (inside[v]) label[v] = arg == null ? FaceRegion.CHEEKS : arg;
            else if (best >= OUTSIDE_MIN_SCORE && head.z(v) > 0.8) label[v] = arg;
        }
        for (Map.Entry<ContourCurve, int[]> e : curves.entrySet()) {
            FaceRegion r = switch (e.getKey()) {
                case LEFT_EYE, RIGHT_EYE -> FaceRegion.EYES;
                case LEFT_EYEBROW, RIGHT_EYEBROW -> FaceRegion.EYEBROWS;
                case NOSE -> FaceRegion.NOSE;
                case UPPER_LIP, LOWER_LIP -> FaceRegion.MOUTH;
                case FACE_BORDER -> FaceRegion.FACE_BORDER;
            };
            for (int v : e.getValue()) label[v] = r;
        }
        EnumMap<FaceRegion, int[]> out = new EnumMap<>(FaceRegion.class);
        for (FaceRegion r : FaceRegion.values()) {
            TreeSet<Integer> s = new TreeSet<>();
            for (int v = 0; v < nv; v++) if (label[v] == r) s.add(v);
            out.put(r, s.stream().mapToInt(Integer::intValue).toArray());
        }
        return out;
    }



    int mirror(int v) {
        int best = -1;
        double bd = Double.POSITIVE_INFINITY;
        for (int u = 0; u < head.vertexCount(); u++) {
            double d = Chains.sq(head.x(u) + head.x(v)) + Chains.sq(head.y(u) - head.y(v))
                    + Chains.sq(head.z(u) - head.z(v));
            if (d < bd) { bd = d; best = u; }
        }
        if (bd > 1e-8) throw new IllegalStateException("vertex " + v + " has no mirror vertex");
        return best;
    }

    static int[] ints(JsonNode a) {
        int[] r = new int[a.size()];
        for (int i = 0; i < r.length; i++) r[i] = a.get(i).intValue();
        return r;
    }

}
