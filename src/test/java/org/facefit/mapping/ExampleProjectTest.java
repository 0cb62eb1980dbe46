package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.quality.MappingQuality;
import org.junit.jupiter.api.Test;

/** The shipped example project (examples/biden_whitehouse_pd.facefit.json) reads, has every contour and maps fold-free. */
class ExampleProjectTest {
    /** The feature points land on their texture points (the acceptance bound of the default project). */
    static final double MAX_FEATURE_ERROR_PX = 0.5;

    @Test
    void bidenExampleMapsWithoutFoldsAndItsPointsOnThePhoto() throws Exception {
        Path file = Path.of("examples/biden_whitehouse_pd.facefit.json");
        assertTrue(Files.isRegularFile(file), "run from the repository root: " + file.toAbsolutePath());
        Project p = ProjectIO.read(file);
        InterleavedU8 photo = ImageFiles.read(p.resolve(p.textureSource()));
        for (Correspondence c : p.correspondences().all()) {
            assertTrue(c.texture().isInside(photo.width, photo.height), "correspondence " + c.id() + " at " + c.texture());
        }
        for (FeatureContour.Name n : new FeatureContour.Name[] {FeatureContour.Name.MOUTH_INNER, FeatureContour.Name.MOUTH_OUTER,
            FeatureContour.Name.LEFT_EYE, FeatureContour.Name.RIGHT_EYE, FeatureContour.Name.FACE_BORDER}) {
            assertEquals(Project.defaultProject().contour(n).orElseThrow().size(), p.contour(n).orElseThrow().size(), n.name());
        }
        MappingSession s = new MappingSession(p, EmbeddedData.genericHead(), photo.width, photo.height);
        s.solve();
        s.settle();
        MappingQuality q = s.quality();
        assertEquals(0, q.flippedTriangles(), q.summary());
        assertTrue(q.featureErrorMaxPx() < MAX_FEATURE_ERROR_PX, q.summary());
        s.fitTemplates();
        s.textureTemplateParameters().forEach(s::setTemplateParameters);
        s.endDrag();
        s.settle();
        MappingQuality t = s.quality();
        assertEquals(0, t.flippedTriangles(), "with templates: " + t.summary());
        assertTrue(t.featureErrorMaxPx() < MAX_FEATURE_ERROR_PX, "with templates: " + t.summary());
    }
}
