package org.facefit.ui.doc;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.facefit.correspond.Correspondence;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.project.Project;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * File → New from photo… through {@link DocumentFiles} with the real models: the document becomes
 * the default project on the photo with every texture point suggested (unsaved, untitled); a photo
 * without a face is one message and the document stays as it was.
 */
class NewFromPhotoTest {
    static final long WAIT_S = 60;
    /** Suggested points against the default project's checked ones on its own photo, pixels. */
    static final double MEAN_PX = 2.0;

    @TempDir
    Path dir;

    @BeforeAll
    static void headless() { Dialogs.use(Dialogs.headless()); }

    /** Counts the end of the task, success or failure. */
    static final class Waiting implements DocumentFiles.Host {
        final CountDownLatch ended = new CountDownLatch(1);
        final java.util.List<String> errors = new java.util.ArrayList<>();
        volatile String status = "";
        @Override public void showProject(Project p) { ended.countDown(); }
        @Override public void rememberRecent(Path f) { }
        @Override public void status(String m) { status = m; }
        @Override public void error(String t, String m) { errors.add(m); ended.countDown(); }
    }

    private DocumentFiles current;

    /** The autosave's timers stopped and its writes done before the temporary folder is deleted. */
    @AfterEach
    void endAutosave() throws Exception {
        if (current != null) DocumentFilesTest.edt(() -> { current.autosave().cleanExit(); return null; });
    }

    private DocumentFiles files(Waiting host) throws Exception {
        return current = DocumentFilesTest.edt(() -> new DocumentFiles(null, new ProjectDocument(Project.defaultProject()), host,
                new RecoveryStore(dir.resolve("recovery")), DocumentFilesTest.NEVER_S, 1).start());
    }

    @Test
    void photoGivesADocumentWithEverySuggestedPoint() throws Exception {
        Path photo = dir.resolve("portrait.png");
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            Files.copy(in, photo);
        }
        Waiting host = new Waiting();
        DocumentFiles f = files(host);
        DocumentFilesTest.edt(() -> f.newFromPhoto(photo));
        assertTrue(host.ended.await(WAIT_S, TimeUnit.SECONDS), "the task ended");
        assertTrue(host.errors.isEmpty(), "errors: " + host.errors);
        Project p = DocumentFilesTest.edt(() -> f.document().project());
        assertTrue(DocumentFilesTest.edt(() -> f.document().isDirty() && f.document().isUntitled()), "unsaved and untitled");
        assertEquals(photo.toAbsolutePath().normalize().toString(), p.textureSource());
        Project ref = Project.defaultProject();
        double sum = 0;
        for (Correspondence c : ref.correspondences().all()) {
            Correspondence s = p.correspondences().byId(c.id());
            assertEquals(c.name(), s.name());
            assertEquals(c.mesh(), s.mesh(), c.name() + ": the embedded head's point");
            sum += Math.hypot(s.texture().x() - c.texture().x(), s.texture().y() - c.texture().y());
        }
        double mean = sum / ref.correspondences().size();
        assertTrue(mean <= MEAN_PX, "mean " + mean + " px");
        assertTrue(host.status.contains(ref.correspondences().size() + " points suggested"), host.status);
    }

    @Test
    void photoWithoutAFaceIsOneMessage() throws Exception {
        Path photo = dir.resolve("grey.png");
        var img = Rgba.create(320, 240);
        for (int y = 0; y < 240; y++) for (int x = 0; x < 320; x++) Rgba.set(img, x, y, 0xFF000000 | (x * 255 / 320) * 0x010101);
        ImageFiles.writePng(img, photo);
        Waiting host = new Waiting();
        DocumentFiles f = files(host);
        long before = DocumentFilesTest.edt(() -> f.document().revision());
        DocumentFilesTest.edt(() -> f.newFromPhoto(photo));
        assertTrue(host.ended.await(WAIT_S, TimeUnit.SECONDS), "the task ended");
        assertEquals(java.util.List.of("grey.png: no face found"), host.errors);
        assertEquals(before, (long) DocumentFilesTest.edt(() -> f.document().revision()), "the document is unchanged");
    }
}
