package org.facefit.teach.space;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.PcaBuilder;
import org.facefit.facespace.PopulationSampler;
import org.facefit.facespace.ReferenceModel;
import org.facefit.facespace.TargetLibrary;
import org.facefit.teach.StageTable;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** The face-space lesson's stages and tables on a small space (10 faces of the built-in population). */
class FaceSpaceTablesTest {
    static FaceSpaceLesson lesson;

    @BeforeAll
    static void build() throws IOException {
        ReferenceModel ref = ReferenceModel.embedded();
        List<double[]> faces = new PopulationSampler(TargetLibrary.embedded(), ref.mesh().positions())
                .sampleAligned(PopulationSampler.Config.defaults().withCount(10), ref);
        FaceSpace fs = FaceSpace.build(faces, ref, PcaBuilder.DEFAULT_KEEP);
        lesson = FaceSpaceLesson.of(ref, fs, faces.subList(0, 4));
    }

    @Test
    void everyStageHasTextAndATable() {
        Set<String> stems = new HashSet<>();
        for (FaceSpaceStage s : FaceSpaceStage.values()) {
            assertTrue(s.html().contains(s.number() + ". " + s.title()), s.name());
            assertTrue(stems.add(s.fileStem()), s.fileStem());
            StageTable t = FaceSpaceTables.of(s, lesson);
            assertTrue(!t.rows().isEmpty(), s.name());
            for (List<String> r : t.rows()) assertEquals(t.header().size(), r.size(), s.name());
            assertTrue(t.toCsv().startsWith(String.join(",", t.header()) + "\n"), s.name());
        }
        assertEquals(6, stems.size());
    }

    @Test
    void curvesAndLandmarksListTheReference() {
        int n = 0;
        for (ContourCurve c : ContourCurve.values()) n += lesson.reference().curve(c).length;
        assertEquals(n, FaceSpaceTables.of(FaceSpaceStage.CURVES, lesson).rows().size());
        assertEquals(lesson.landmarks().size(), FaceSpaceTables.of(FaceSpaceStage.LANDMARKS, lesson).rows().size());
        assertEquals(FaceRegion.values().length, FaceSpaceTables.of(FaceSpaceStage.REGIONS, lesson).rows().size());
    }

    @Test
    void modesAccumulateToTheExplainedShare() {
        List<List<String>> rows = FaceSpaceTables.of(FaceSpaceStage.MODES, lesson).rows();
        assertEquals(lesson.space().global().modeCount(), rows.size());
        double sum = 0;
        for (List<String> r : rows) sum += Double.parseDouble(r.get(3));
        assertEquals(Double.parseDouble(rows.get(rows.size() - 1).get(4)), sum, 1e-12);
    }

    @Test
    void populationFacesAreMembersOfTheSpace() {
        List<List<String>> rows = FaceSpaceTables.of(FaceSpaceStage.POPULATION, lesson).rows();
        assertEquals(4, rows.size());
        // with keep 98 % a member reconstructs to a small fraction of the head (about 2.3 units tall)
        for (List<String> r : rows) assertTrue(Double.parseDouble(r.get(r.size() - 2)) < 0.05, r.toString());
    }

    @Test
    void theShownProportionIsTheRatioOfItsMeasurements() {
        List<List<String>> rows = FaceSpaceTables.of(FaceSpaceStage.PROPORTION, lesson).rows();
        List<List<String>> shown = rows.stream().filter(r -> r.get(8).equals("1")).toList();
        assertEquals(1, shown.size());
        assertEquals(FaceSpaceLesson.DEFAULT_PROPORTION, shown.get(0).get(0));
        double a = measured("al-al"), b = measured("n-sn");
        assertEquals(a / b, Double.parseDouble(shown.get(0).get(3)), 1e-9);
    }

    private static double measured(String id) {
        for (AnthropometryReport.MeasuredValue m : lesson.mean().measurements()) {
            if (m.measurement().id().equals(id)) return m.value();
        }
        throw new AssertionError("no measurement " + id);
    }
}
