package org.facefit.tools;

import java.awt.image.BufferedImage;
import java.io.InputStream;
import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.files.AtomicFiles;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.texture.RestOfHeadFill;
import org.facefit.ui.StartMapCache;
import org.facefit.ui.edit.SessionEditModel;

/**
 * Builds the start-up mapping bundled in the jar ({@link StartMapCache#BUNDLED_RESOURCE}): the embedded
 * default project mapped as the window's editor maps it at start (the session with its stored templates),
 * its per-vertex UVs and the rendering texture ({@link RestOfHeadFill}), in the start-up cache's format.
 * Run from the repository root after any change to the embedded head, photo, default project or the mapping:
 * {@code mvn -o -q -B test-compile dependency:build-classpath -Dmdep.outputFile=cp.txt}, then
 * {@code java -cp target/classes:target/test-classes:$(cat cp.txt) org.facefit.tools.StartMapBuilder}
 * (docs/ui.md, first section).
 */
public final class StartMapBuilder {
    /** Where the bundled mapping is written, from the repository root. */
    public static final Path OUT = Path.of("src/main/resources" + StartMapCache.BUNDLED_RESOURCE);

    private StartMapBuilder() {
    }

    public static void main(String[] args) throws Exception {
        long t0 = System.nanoTime();
        StartMapCache.Entry e = compute();
        byte[] bytes = StartMapCache.encode(e);
        AtomicFiles.write(OUT, bytes, true);
        System.out.printf("%s: %d vertices, texture %d x %d, %d bytes, %.1f s%n", OUT, e.uv().length / 2,
                e.texture().getWidth(), e.texture().getHeight(), bytes.length, (System.nanoTime() - t0) / 1e9);
    }

    /** A fresh mapping of the embedded default project on the embedded head and photo. */
    public static StartMapCache.Entry compute() throws Exception {
        BufferedImage photo;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.toBufferedImage(ImageFiles.read(in, "embedded photo"));
        }
        Mesh head = EmbeddedData.genericHead();
        MappingSession s = new MappingSession(Project.defaultProject(), head, photo.getWidth(), photo.getHeight());
        new SessionEditModel(s);
        double[] uv = s.uvs();
        MappingSnapshot snap = s.snapshot();
        Mesh shape = Mesh.of(s.mesh().positions().clone(), s.mesh().triangles().clone());
        BufferedImage tex = s.project().mapping().fillsOutside()
                ? ImageFiles.toBufferedImage(RestOfHeadFill.prepare(ImageFiles.fromBufferedImage(photo), shape, snap,
                        RestOfHeadFill.Config.DEFAULT).texture())
                : photo;
        return new StartMapCache.Entry(uv, tex);
    }
}
