package org.facefit.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.Locale;
import org.facefit.mapping.MappingSession;
import org.facefit.param.untangle.Untangler;
import org.facefit.quality.MappingQuality;

/** The parts of {@code ./facefit map}'s metrics.json read off a mapping session: options, quality, timings. */
final class MapMetrics {
    private MapMetrics() {
    }

    /** metrics.json: the mapping options in use, the interior constraints and the ignored correspondences. */
    static void putMappingOptions(ObjectNode metrics, MappingSession s) {
        ObjectNode m = metrics.putObject("mapping");
        m.put("parameterization", s.weightKind().projectName());
        m.put("interpolateContours", s.interpolatesContours());
        m.put("region", s.project().mapping().region().name());
        m.put("fillOutside", s.project().mapping().fillOutside());
        metrics.put("interiorConstraints", s.interiorConstraintIds().size());
        ArrayNode in = metrics.putArray("interiorConstraintIds");
        for (int id : s.interiorConstraintIds()) in.add(id);
        metrics.put("ignoredCorrespondences", s.ignoredCorrespondences().size());
        ArrayNode ig = metrics.putArray("ignoredCorrespondenceIds");
        for (int id : s.ignoredCorrespondences()) ig.add(id);
    }

    static ObjectNode qualityJson(ObjectMapper json, MappingSession s) {
        ObjectNode n = json.createObjectNode();
        put(n.putObject("wholeHead"), s.quality());
        put(n.putObject("face"), s.faceQuality());
        if (s.isUntangleOn()) {
            ObjectNode lin = n.putObject("linear");
            put(lin.putObject("wholeHead"), s.linearQuality(false));
            put(lin.putObject("face"), s.linearQuality(true));
            Untangler.Result r = s.untangleResult();
            if (r != null) {
                n.putObject("untangle").put("badBefore", r.badBefore()).put("badAfter", r.badAfter()).put("rounds", r.rounds())
                        .put("freeVerticesLastRound", r.freeVertices()).put("epsilonSteps", r.outerIterations())
                        .put("lbfgsIterations", r.lbfgsIterations()).put("pinnedBad", r.pinnedBad())
                        .put("contourVertexMovePx", 0.0);
            }
        }
        return n;
    }

    private static void put(ObjectNode n, MappingQuality q) {
        n.put("featureErrorMeanPx", q.featureErrorMeanPx());
        n.put("featureErrorMaxPx", q.featureErrorMaxPx());
        n.put("flippedTriangles", q.flippedTriangles());
        n.put("degenerateTriangles", q.degenerateTriangles());
        n.put("stretchL2", q.stretchL2());
        n.put("stretchLInf", q.stretchLInf());
        n.put("angleDistortionMean", q.angleDistortionMean());
        n.put("angleDistortionMax", q.angleDistortionMax());
    }

    static ObjectNode timings(ObjectMapper json, MappingSession s) {
        ObjectNode n = json.createObjectNode();
        s.timingsNanos().forEach((k, v) -> n.put(k.name().toLowerCase(Locale.ROOT), v / 1e6));
        return n;
    }
}
