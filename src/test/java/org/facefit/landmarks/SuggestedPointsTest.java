package org.facefit.landmarks;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.facefit.correspond.Correspondence;
import org.facefit.image.io.ImageFiles;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Suggested texture points against the checked points of the default project (astronaut, 512²) and
 * of the second portrait's example project (its 76 points checked by eye on zoomed overlays; the
 * figures are in docs/landmarks-suggest.md), on the photos and on copies made here: rotated ±30°, mirrored,
 * cropped, rescaled; a two-face picture and a picture without a face. On failure the overlay of the
 * failing image is written to target/landmarks-failures.
 */
class SuggestedPointsTest {
    /** The done-when targets on the 512² portrait: mean and max distance in pixels. */
    static final double MEAN_PX = 2.0, MAX_PX = 6.0;
    /** The same targets relative to the outer eye distance of the 512² portrait (61 px), for other photos. */
    static final double MEAN_EYE = MEAN_PX / 61.3, MAX_EYE = MAX_PX / 61.3;
    static final Path FAILURES = Path.of("target", "landmarks-failures");

    static FaceModels models;
    static PhotoLandmarker landmarker;
    static PointSuggester suggester;

    @BeforeAll
    static void load() {
        models = FaceModels.load();
        landmarker = new PhotoLandmarker(models);
        suggester = PointSuggester.embedded();
    }

    @AfterAll
    static void close() { models.close(); }

    @Test
    void astronautWithinTargets() throws Exception {
        InterleavedU8 img = Portraits.astronaut();
        double[] e = errors(img, expected(Project.defaultProject()), identity(), "astronaut");
        assertTrue(e[0] <= MEAN_PX && e[1] <= MAX_PX, "astronaut: mean " + e[0] + " px, max " + e[1] + " px");
    }

    @Test
    void bidenWithinTargets() throws Exception {
        checkRelative(Portraits.biden(), bidenExpected(), identity(), "biden");
    }

    @Test
    void variantsOfBothPortraits() throws Exception {
        Map<String, double[]> a = expected(Project.defaultProject()), b = bidenExpected();
        InterleavedU8 ai = Portraits.astronaut(), bi = Portraits.biden();
        for (double deg : new double[] {30, -30}) {
            check(ImageVariants.rotated(ai, deg), a);
            check(ImageVariants.rotated(bi, deg), b);
        }
        check(ImageVariants.rescaled(ai, 2.5), a);
        check(ImageVariants.rescaled(bi, 0.6), b);
        check(ImageVariants.cropped(ai, 120, 30, 220, 220), a);
        check(ImageVariants.cropped(bi, 250, 100, 640, 640), b);
        checkMirrored(ImageVariants.mirrored(ai), a);
        checkMirrored(ImageVariants.mirrored(bi), b);
    }

    @Test
    void twoFacesTakeTheLargestAndListTheOther() throws Exception {
        InterleavedU8 upper = ImageVariants.cropped(Portraits.biden(), 0, 0, 970, 1100).image();
        InterleavedU8 two = ImageVariants.sideBySide(upper, Portraits.astronaut(), 1.5);
        LandmarkResult r = landmarker.landmarks(two);
        assertTrue(r.found(), "two faces: " + LandmarkResult.NO_FACE);
        assertEquals(1, r.others().size(), "two faces: others " + r.others());
        Detection other = r.others().get(0);
        assertTrue(other.x0() > 970, "the astronaut (right half) is the other face: " + other);
        assertTrue(r.require().detection().centreX() < 970, "the larger face (biden, left half) is taken");
    }

    @Test
    void noFaceIsAClearResult() throws Exception {
        InterleavedU8 none = ImageVariants.cropped(Portraits.astronaut(), 280, 300, 232, 212).image();
        LandmarkResult r = landmarker.landmarks(none);
        assertFalse(r.found(), "the helmet corner has no face: " + r.face());
        NoFaceException e = org.junit.jupiter.api.Assertions.assertThrows(NoFaceException.class, r::require);
        assertEquals("no face found", e.getMessage());
    }

    private void check(ImageVariants.Variant v, Map<String, double[]> exp) throws Exception {
        Map<String, double[]> moved = new HashMap<>();
        exp.forEach((k, p) -> moved.put(k, v.apply(p[0], p[1])));
        checkRelative(v.image(), moved, identity(), v.name());
    }

    private void checkMirrored(ImageVariants.Variant v, Map<String, double[]> exp) throws Exception {
        Map<String, double[]> moved = new HashMap<>();
        exp.forEach((k, p) -> moved.put(mirrorName(k), v.apply(p[0], p[1])));
        checkRelative(v.image(), moved, identity(), v.name());
    }

    private void checkRelative(InterleavedU8 img, Map<String, double[]> exp, Map<String, String> names, String what) throws Exception {
        double eye = 0;
        double[] e = errors(img, exp, names, what);
        eye = e[2];
        assertTrue(e[0] <= MEAN_EYE * eye && e[1] <= MAX_EYE * eye,
                what + ": mean " + e[0] + " px, max " + e[1] + " px, eye distance " + eye + " px");
    }

    /** {mean, max, outer eye distance} of the suggested points against {@code exp}, by name. */
    private double[] errors(InterleavedU8 img, Map<String, double[]> exp, Map<String, String> names, String what) throws Exception {
        LandmarkResult r = landmarker.landmarks(img);
        if (!r.found()) {
            writeFailure(img, r, List.of(), what);
            throw new AssertionError(what + ": " + LandmarkResult.NO_FACE);
        }
        List<SuggestedPoint> pts = suggester.suggest(r.require());
        double sum = 0, max = 0;
        int n = 0;
        for (SuggestedPoint p : pts) {
            double[] q = exp.get(p.name());
            if (q == null) continue;
            double d = Math.hypot(p.x() - q[0], p.y() - q[1]);
            sum += d;
            max = Math.max(max, d);
            n++;
        }
        assertEquals(exp.size(), n, what + ": every named point compared");
        double eye = r.require().outerEyeDistance();
        System.out.printf("%s: mean %.2f px, max %.2f px, eye distance %.1f px (mean %.2f %%, max %.2f %% of it)%n",
                what, sum / n, max, eye, 100 * sum / n / eye, 100 * max / eye);
        double[] out = {sum / n, max, eye};
        if (out[0] > MEAN_EYE * eye || out[1] > MAX_EYE * eye) writeFailure(img, r, pts, what);
        return out;
    }

    private static void writeFailure(InterleavedU8 img, LandmarkResult r, List<SuggestedPoint> pts, String what) throws Exception {
        Files.createDirectories(FAILURES);
        ImageFiles.writePng(LandmarkOverlay.draw(img, r, pts), FAILURES.resolve(what.replaceAll("[^A-Za-z0-9.-]", "_") + ".png"));
    }

    private static Map<String, String> identity() { return Map.of(); }

    static Map<String, double[]> expected(Project p) {
        Map<String, double[]> out = new HashMap<>();
        for (Correspondence c : p.correspondences().all()) out.put(c.name(), new double[] {c.texture().x(), c.texture().y()});
        return out;
    }

    static Map<String, double[]> bidenExpected() throws Exception {
        return expected(ProjectIO.read(Portraits.BIDEN_PROJECT));
    }

    /** The name a point takes in the mirrored photo: sides swap, and the lid and lip points run the other way. */
    static String mirrorName(String n) {
        List<Integer> sil = List.of(10, 338, 297, 332, 284, 251, 389, 356, 454, 323, 361, 288, 397, 365, 379, 378, 400, 377,
                152, 148, 176, 149, 150, 136, 172, 58, 132, 93, 234, 127, 162, 21, 54, 103, 67, 109);
        if (n.startsWith(FeatureMap.BORDER_PREFIX)) {
            int i = sil.indexOf(Integer.parseInt(n.substring(FeatureMap.BORDER_PREFIX.length())));
            return FeatureMap.BORDER_PREFIX + sil.get((sil.size() - i) % sil.size());
        }
        if (n.matches("(ch|en|ex)_[lr]")) return n.substring(0, 3) + (n.endsWith("l") ? "r" : "l");
        String[] parts = n.split("_");
        int k = Integer.parseInt(parts[parts.length - 1]);
        if (n.startsWith("mouth")) return parts[0] + "_" + parts[1] + "_" + (7 - k);
        if (n.startsWith("lips")) return parts[0] + "_" + parts[1] + "_" + (10 - k);
        String side = parts[1].equals("l") ? "r" : "l";
        return "eye_" + side + "_" + parts[2] + "_" + (5 - k);
    }
}
