package org.facefit.tools;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.Color;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * Renders check views of landmarks: {@code LandmarkCheck <landmarks.json> <outDir> [numbered]}.
 * Reads either the heuristic file (landmarks_head_only_idx) or FaceFit's landmarks.json.
 */
public final class LandmarkCheck {
    public static void main(String[] args) throws Exception {
        Mesh head = EmbeddedData.genericHead();
        MeshTopology topo = MeshTopology.of(head);
        JsonNode root;
        try (InputStream in = Files.newInputStream(Path.of(args[0]))) {
            root = new ObjectMapper().readTree(in);
        }
        Map<String, Integer> lm = new LinkedHashMap<>();
        JsonNode l = root.has("landmarks") ? root.get("landmarks") : root.get("landmarks_head_only_idx");
        for (Iterator<Map.Entry<String, JsonNode>> it = l.fields(); it.hasNext(); ) {
            Map.Entry<String, JsonNode> e = it.next();
            lm.put(e.getKey(), e.getValue().isInt() ? e.getValue().intValue() : e.getValue().get("vertex").intValue());
        }
        List<int[]> loops = new ArrayList<>(topo.boundaryLoops());
        Map<String, int[]> contours = new LinkedHashMap<>();
        if (root.has("contours")) {
            for (Iterator<Map.Entry<String, JsonNode>> it = root.get("contours").fields(); it.hasNext(); ) {
                Map.Entry<String, JsonNode> e = it.next();
                JsonNode vs = e.getValue().get("vertices");
                int[] a = new int[vs.size()];
                for (int i = 0; i < a.length; i++) a[i] = vs.get(i).intValue();
                contours.put(e.getKey(), a);
            }
        }
        Path out = Path.of(args[1]);
        Files.createDirectories(out);
        boolean numbered = args.length > 2;
        Color[] colors = {new Color(0, 120, 255), new Color(255, 140, 0), new Color(160, 0, 200), new Color(0, 160, 80)};
        record Win(String name, HeadViews.View view, double cx, double cy, double half) { }
        List<Win> wins = List.of(
                new Win("front", HeadViews.View.FRONT, 0, 7.25, 1.25),
                new Win("side", HeadViews.View.SIDE_LEFT, -0.65, 7.25, 1.25),
                new Win("side-right", HeadViews.View.SIDE_RIGHT, 0.65, 7.25, 1.25),
                new Win("eye-left", HeadViews.View.FRONT, 0.32, 7.28, 0.22),
                new Win("eye-right", HeadViews.View.FRONT, -0.32, 7.28, 0.22),
                new Win("mouth", HeadViews.View.FRONT, 0, 6.6, 0.4),
                new Win("nose-side", HeadViews.View.SIDE_LEFT, -1.4, 7.0, 0.4),
                new Win("nose", HeadViews.View.FRONT, 0, 6.85, 0.2),
                new Win("jaw", HeadViews.View.SIDE_LEFT, -0.3, 6.6, 0.5),
                new Win("chin-side", HeadViews.View.SIDE_LEFT, -1.2, 6.4, 0.4));
        for (Win win : wins) {
            HeadViews hv = new HeadViews(head, win.view(), 900, 900, win.cx(), win.cy(), win.half());
            if (numbered && win.half() < 1) {
                List<Integer> ids = new ArrayList<>();
                if (win.name().equals("nose") || win.name().equals("jaw")) {
                    for (int v = 0; v < head.vertexCount(); v++) ids.add(v);
                } else {
                    for (int[] lp : loops) for (int v : lp) ids.add(v);
                }
                hv.numberVertices(ids);
            }
            for (int[] lp : loops.subList(1, loops.size())) hv.drawLoop(lp, true, new Color(0, 170, 170));
            int i = 0;
            for (int[] c : contours.values()) hv.drawLoop(c, true, colors[i++ % colors.length]);
            hv.mark(lm, Color.RED, true);
            hv.caption(win.name() + " (" + win.view() + ") — " + args[0]);
            hv.write(out.resolve(win.name() + ".png"));
        }
        System.out.println("loops: " + loops.size());
        for (int[] lp : loops) {
            double sx = 0, sy = 0, sz = 0;
            for (int v : lp) { sx += head.x(v); sy += head.y(v); sz += head.z(v); }
            System.out.printf("loop len %d first %d centroid %.3f %.3f %.3f%n", lp.length, lp[0], sx / lp.length, sy / lp.length, sz / lp.length);
        }
        for (Map.Entry<String, Integer> e : lm.entrySet()) {
            int v = e.getValue();
            System.out.printf("%-10s %5d  %.3f %.3f %.3f%n", e.getKey(), v, head.x(v), head.y(v), head.z(v));
        }
    }
}
