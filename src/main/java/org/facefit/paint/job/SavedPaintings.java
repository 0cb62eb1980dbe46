package org.facefit.paint.job;

import boofcv.struct.image.InterleavedU8;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.facespace.ReferenceModel;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.paint.AnalogyParams;
import org.facefit.project.ProjectPainting;

/**
 * A painting as the project keeps it ({@link ProjectPainting}, the {@code paint} section) and back: the texture as
 * PNG, the painted face's positions and the paint layout's UVs, with the example, the face and the options it was
 * painted with (crafting paper §4).
 */
public final class SavedPaintings {
    private SavedPaintings() {
    }

    /**
     * The project's record of {@code p}.
     *
     * @param example the example's source as the project names sources ({@code embedded:portrait} or a path)
     * @param face    which face was painted, for the user
     */
    public static ProjectPainting of(PaintedFace p, String example, String face, PaintSettings s, String method) {
        Mesh m = p.mesh();
        if (!m.hasTexCoords()) throw new IllegalArgumentException("the painted face has no texture coordinates");
        byte[] png;
        try {
            png = ImageFiles.pngBytes(p.texture());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return new ProjectPainting(example, face, method, options(s), m.positions().clone(), m.texCoords().clone(),
                m.triangleTexCoords().clone(), png);
    }

    /** The settings by name, as the project stores them. */
    static Map<String, Object> options(PaintSettings s) {
        AnalogyParams a = s.analogy();
        Map<String, Object> o = new LinkedHashMap<>();
        o.put("textureSize", (long) s.textureSize());
        o.put("portraitSize", (long) s.portraitSize());
        o.put("seed", a.seed());
        o.put("levels", (long) a.levels());
        o.put("fineSize", (long) a.fineSize());
        o.put("coarseSize", (long) a.coarseSize());
        o.put("kappa", a.kappa());
        o.put("searchNodes", (long) a.searchNodes());
        o.put("trees", (long) a.trees());
        o.put("remapLuminance", a.remapLuminance());
        o.put("colour", a.colour().name());
        o.put("candidates", (long) a.candidates());
        o.put("reuse", a.reuse());
        return o;
    }

    /**
     * The painted face: the reference face's triangles with the saved positions and UVs. A painting for another
     * topology is a {@link PaintInputException} naming both counts.
     */
    public static Mesh mesh(ProjectPainting p) {
        Mesh ref = ReferenceModel.embedded().mesh();
        if (p.vertexCount() != ref.vertexCount() || p.triangleUv().length != ref.triangles().length) {
            throw new PaintInputException("the project's painting is for " + p.vertexCount() + " vertices and " + p.triangleUv().length / 3
                    + " triangles, the standard face has " + ref.vertexCount() + " and " + ref.triangleCount());
        }
        Mesh m = Mesh.of(p.positions(), ref.triangles().clone());
        m.setTexCoords(p.uv(), p.triangleUv());
        return m;
    }

    /** The painted texture (RGBA). */
    public static InterleavedU8 texture(ProjectPainting p) {
        try {
            return ImageFiles.read(new ByteArrayInputStream(p.png()), "the project's painting");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
