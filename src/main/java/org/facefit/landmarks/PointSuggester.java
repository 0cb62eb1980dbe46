package org.facefit.landmarks;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * FaceFit's named feature points from a face's landmarks, through the {@link FeatureMap}.
 *
 * <p>Confidence: the landmark model's face presence, times, for face-border points, how much of that
 * side of the face the camera sees. The side is read from the nose tip (landmark 1) between the
 * cheek silhouette points 234 and 454: a frontal face puts it half-way (r = ½); as the head turns,
 * the far side's border runs onto the jaw's silhouette rather than the true border and its
 * confidence falls linearly to {@link #MIN_SIDE_CONFIDENCE} at r = 0 or 1.
 */
public final class PointSuggester {
    static final double MIN_SIDE_CONFIDENCE = 0.2;
    private final FeatureMap map;

    public PointSuggester(FeatureMap map) {
        this.map = map;
    }

    public static PointSuggester embedded() { return new PointSuggester(FeatureMap.embedded()); }

    public FeatureMap map() { return map; }

    /** Every named point of the map on this face, in the map's order. */
    public List<SuggestedPoint> suggest(FaceLandmarks lm) {
        double[] xy = new double[2 * FaceLandmarks.POINTS];
        for (int i = 0; i < FaceLandmarks.POINTS; i++) {
            xy[2 * i] = lm.x(i);
            xy[2 * i + 1] = lm.y(i);
        }
        return suggest(xy, lm.presence());
    }

    /** The same from bare 2D landmark positions (x, y per landmark) with the given face presence. */
    public List<SuggestedPoint> suggest(double[] xy, double presence) {
        double rx = xy[2 * 454] - xy[2 * 234], ry = xy[2 * 454 + 1] - xy[2 * 234 + 1];
        double len2 = rx * rx + ry * ry;
        double r = len2 > 0 ? ((xy[2] - xy[2 * 234]) * rx + (xy[3] - xy[2 * 234 + 1]) * ry) / len2 : 0.5;
        r = Math.max(0, Math.min(1, r));
        // the image-left side (234) is seen less as the nose moves towards it (r < ½)
        double leftSide = MIN_SIDE_CONFIDENCE + (1 - MIN_SIDE_CONFIDENCE) * Math.min(1, 2 * r);
        double rightSide = MIN_SIDE_CONFIDENCE + (1 - MIN_SIDE_CONFIDENCE) * Math.min(1, 2 * (1 - r));
        double midX = (xy[2 * 234] + xy[2 * 454]) / 2, midY = (xy[2 * 234 + 1] + xy[2 * 454 + 1]) / 2;
        List<SuggestedPoint> out = new ArrayList<>();
        for (Map.Entry<String, double[]> e : map.place(xy).entrySet()) {
            double[] p = e.getValue();
            double c = presence;
            if (e.getKey().startsWith(FeatureMap.BORDER_PREFIX)) {
                double side = (p[0] - midX) * rx + (p[1] - midY) * ry;
                double onAxis = Math.abs(side) / Math.sqrt(Math.max(len2, 1e-12)) / (Math.sqrt(len2) / 2);
                double s = side < 0 ? leftSide : rightSide;
                c *= 1 - Math.min(1, onAxis) * (1 - s);
            }
            out.add(new SuggestedPoint(e.getKey(), p[0], p[1], Math.max(0, Math.min(1, c))));
        }
        return out;
    }
}
