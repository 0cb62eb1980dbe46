package org.facefit.tools;

import boofcv.struct.image.InterleavedU8;
import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.UvOverlay;
import org.facefit.project.Project;
import org.facefit.quality.MappingQuality;

/** Tool (not a test): close-ups of the UV mesh at the mouth and eye corners, linear vs untangled. Args: upscaled texture PNG, scale, out dir. */
public final class UntangleCloseups {
    public static void main(String[] a) throws Exception {
        InterleavedU8 tex = ImageFiles.read(Path.of(a[0]));
        int scale = Integer.parseInt(a[1]);
        Path out = Path.of(a[2]);
        MappingSession s = new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512);
        s.solve();
        double[] px = s.snapshot().featureTexturePx();
        for (int i = 0; i < px.length; i++) px[i] *= scale;
        int[] tris = s.mesh().triangles();
        MappingQuality q = s.quality();
        ImageFiles.writePng(UvOverlay.draw(tex, tris, s.uvs(), q.triangleFlipped(), px), out.resolve("untangled.png"));
        s.untangle(false);
        ImageFiles.writePng(UvOverlay.draw(tex, tris, s.uvs(), s.quality().triangleFlipped(), px), out.resolve("linear.png"));
    }
}
