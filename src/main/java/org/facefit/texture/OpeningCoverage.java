package org.facefit.texture;

import java.util.List;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;

/**
 * How much of the photo's eye and mouth openings the caps behind the head's openings show
 * ({@link OpeningCaps}): per kind, the pixels inside the photo's opening contours (the texture contours of
 * {@code LEFT_EYE}, {@code RIGHT_EYE} and {@code MOUTH_INNER}, §4.3) whose centres some cap triangle's
 * UVs cover, over all the pixels inside those contours. 1 when the caps show the whole opening as the photo
 * has it; less when a cap misses part of it (an opening rim off the contour, a cap that folds), 0 when an
 * opening has no cap. NaN when the photo shows no pixel inside the contours of that kind (a closed mouth).
 */
public final class OpeningCoverage {
    /** Contours whose texture polygon is an opening the caps should show, and the kind each counts for. */
    private static final List<String> EYES = List.of("LEFT_EYE", "RIGHT_EYE");
    private static final String MOUTH = "MOUTH_INNER";

    /** The eye openings' and the mouth opening's coverage. */
    public record Result(double eyes, double mouth) {}

    private OpeningCoverage() {
    }

    /**
     * @param plan     the caps of the head
     * @param capped   the capped head ({@link OpeningCaps.Plan#update}: its UVs)
     * @param contours the mapping's contours (their texture polygons)
     * @param width    texture width (pixels)
     * @param height   texture height
     */
    public static Result of(OpeningCaps.Plan plan, Mesh capped, List<MappingSnapshot.Contour> contours, int width, int height) {
        int n = width * height;
        boolean[] covered = new boolean[n];
        double[] uv = capped.texCoords();
        for (int i = 0; i < plan.openings(); i++) {
            int[] tris = plan.capTriangles(i);
            for (int t = 0; t < tris.length / 3; t++) {
                UvRaster.triangle(uv, tris, t, width, height, (x, y, b0, b1, b2) -> covered[y * width + x] = true);
            }
        }
        long[] eyes = new long[2], mouth = new long[2];
        for (MappingSnapshot.Contour c : contours) {
            long[] into = EYES.contains(c.name()) ? eyes : MOUTH.equals(c.name()) ? mouth : null;
            if (into == null) continue;
            boolean[] inside = new boolean[n];
            int m = c.texturePx().length / 2;
            double[] cuv = new double[2 * m];
            int[] loop = new int[m];
            for (int k = 0; k < m; k++) {
                cuv[2 * k] = c.texturePx()[2 * k] / width;
                cuv[2 * k + 1] = 1 - c.texturePx()[2 * k + 1] / height;
                loop[k] = k;
            }
            UvRaster.polygon(cuv, loop, width, height, inside);
            for (int p = 0; p < n; p++) {
                if (!inside[p]) continue;
                into[0]++;
                if (covered[p]) into[1]++;
            }
        }
        return new Result(ratio(eyes), ratio(mouth));
    }

    private static double ratio(long[] counts) {
        return counts[0] == 0 ? Double.NaN : (double) counts[1] / counts[0];
    }
}
