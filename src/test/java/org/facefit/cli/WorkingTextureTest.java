package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.facefit.correspond.Correspondence;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A photo larger than the working side is reduced and the texture points follow: every (u, v) is unchanged. */
class WorkingTextureTest {
    /** Texture coordinates are exact up to the rounding of a scaled double. */
    static final double TOL_UV = 1e-12;

    @TempDir
    Path dir;

    @Test
    void reducedPhotoKeepsEveryTextureCoordinate() throws Exception {
        Path photo = new HostileCorpus(dir).png("photo.png", 1000, 600);
        Project p = Project.defaultProject();
        p.setTextureSource(photo.toString());
        List<Correspondence> before = p.correspondences().all();
        WorkingTexture w = WorkingTexture.load(p, 256);
        assertTrue(w.reduced());
        assertEquals(1000, w.fileWidth());
        assertEquals(600, w.fileHeight());
        assertEquals(250, w.image().width, "reduced by 4: the smallest power of two that fits 256");
        assertEquals(150, w.image().height);
        for (Correspondence c : before) {
            Correspondence after = p.correspondences().byId(c.id());
            assertEquals(c.texture().u(1000), after.texture().u(250), TOL_UV, "u of " + c.id());
            assertEquals(c.texture().v(600), after.texture().v(150), TOL_UV, "v of " + c.id());
        }
    }

    @Test
    void aPhotoThatFitsKeepsItsPoints() throws Exception {
        Path photo = new HostileCorpus(dir).png("small.png", 200, 100);
        Project p = Project.defaultProject();
        p.setTextureSource(photo.toString());
        List<Correspondence> before = p.correspondences().all();
        WorkingTexture w = WorkingTexture.load(p, 256);
        assertFalse(w.reduced());
        assertEquals(before, p.correspondences().all());
    }
}
