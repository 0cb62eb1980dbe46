package org.facefit.teach.space;

import java.util.List;
import java.util.Map;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.anthropometry.SourceSet;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.PopulationSampler;
import org.facefit.facespace.ReferenceModel;
import org.facefit.facespace.TargetLibrary;

/**
 * The data the face-space lesson ({@link FaceSpaceStage}) shows: the reference face, a face space,
 * the first faces of its population, the anthropometry of the mean face, and the proportion the
 * last stage explains.
 *
 * @param faces      whole-face positions of the population's first faces, aligned to the reference
 * @param mean       the anthropometry of the space's mean face
 * @param proportion id of the proportion of the {@link FaceSpaceStage#PROPORTION} stage
 */
public record FaceSpaceLesson(ReferenceModel reference, FaceSpace space, List<double[]> faces, AnthropometryReport mean,
                              String proportion) {
    /** How many population faces the lesson shows by default. */
    public static final int FACES = 24;
    /** The proportion explained by default: nose width over nose height (al-al / n-sn). */
    public static final String DEFAULT_PROPORTION = "nasal_index";
    /** Millimetres per unit of the embedded head (decimetres). */
    static final double MM_PER_UNIT = 100;

    /** The lesson on the default face space and the first {@value #FACES} faces of the built-in population. */
    public static FaceSpaceLesson defaults(TargetLibrary targets) {
        ReferenceModel ref = ReferenceModel.embedded();
        List<double[]> faces = new PopulationSampler(targets, ref.mesh().positions())
                .sampleAligned(PopulationSampler.Config.defaults().withCount(FACES), ref);
        return of(ref, FaceSpaces.defaultSpace(), faces);
    }

    /** The lesson on the given space and faces, with the Weinberg 2016 female norms. */
    public static FaceSpaceLesson of(ReferenceModel ref, FaceSpace space, List<double[]> faces) {
        FaceMeasurer m = new FaceMeasurer(AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "F"), MM_PER_UNIT);
        return new FaceSpaceLesson(ref, space, List.copyOf(faces), m.measure(space.meanFace(), ref.landmarks()), DEFAULT_PROPORTION);
    }

    /** The reference's landmarks, Farkas code to vertex. */
    public Map<String, Integer> landmarks() {
        return reference.landmarks();
    }
}
