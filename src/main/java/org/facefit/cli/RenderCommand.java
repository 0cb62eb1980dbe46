package org.facefit.cli;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.mesh.io.MeshReadResult;
import org.facefit.render.Camera;
import org.facefit.render.GlUnavailableException;
import org.facefit.render.OffscreenRenderer;
import org.facefit.render.SceneRenderer;
import org.facefit.mesh.io.TextureFiles;
import org.facefit.image.Downsample;

/** {@code ./facefit render}: one offscreen image of a mesh (default: the embedded head) as PNG. */
public final class RenderCommand implements Command {
    static final int MAX_SIDE = 4096;   // 4096² × 4 MSAA samples is already ~0.5 GB of software framebuffer

    @Override
    public String name() {
        return "render";
    }

    @Override
    public String summary() {
        return "render a mesh offscreen (no display) to a PNG";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit render [options] --out OUT.png

                Renders a mesh with OpenGL offscreen (Mesa OSMesa or EGL; no display needed). Without
                --mesh it renders a project's mapped head (default: the embedded default project), as the
                app and `map` show it: the photo mapped onto the head, the rest of the head filled.

                Options:
                  --out FILE         the PNG to write (required)
                  --project FILE     the project whose mapped head is rendered (default: the embedded
                                     default project)
                  --mesh FILE        an OBJ, PLY, STL, glTF or GLB mesh, recognised by its content,
                                     rendered with its own UVs (no mapping); a glTF's embedded
                                     base-colour texture is used when --texture is not given
                  --unmapped         the embedded generic head with its own UVs (no mapping)
                  --texture FILE     an image (PNG, JPEG, ...) mapped by the mesh's UVs
                                     (default in textured mode: the embedded NASA portrait; with a
                                     project: its rendering texture)
                  --mode MODE        shaded | textured | wireframe
                                     (default: textured for a project, when --texture is given or
                                     the mesh carries a texture, else shaded)
                  --wireframe        draw the triangle edges over the surface
                  --view VIEW        front | side | three-quarter | back | right | top (default front);
                                     side looks at the character's left (+x), three-quarter is
                                     halfway from the front
                  --size WxH         image size in pixels (default 800x800, at most 4096 a side)
                """;
    }

    @Override
    public int run(List<String> argv, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("out").option("mesh").option("project").option("texture").option("mode").option("view")
                .option("size").flag("wireframe").flag("unmapped").parse(argv);
        if (a.has("mesh") && a.has("project")) throw new CliException("--mesh and --project: give one (a project names its mesh)");
        if (a.has("unmapped") && a.has("project")) throw new CliException("--unmapped and --project: give one");
        if (!a.positional().isEmpty()) throw new CliException("unexpected argument '" + a.positional().get(0) + "' (see ./facefit render --help)");
        a.requireOutputNotInput("out", "mesh", "texture");
        Path outFile = Path.of(a.require("out"));
        SceneRenderer.Mode asked = a.has("mode") ? mode(a.get("mode", "")) : null;
        Camera.Preset preset = view(a.get("view", "front"));
        int[] size = size(a.get("size", "800x800"));
        Path outDir = outFile.toAbsolutePath().getParent();
        if (outDir != null && !Files.isDirectory(outDir)) throw new CliException(outFile + ": the folder " + outDir + " does not exist");
        // the texture file first: a bad one is refused before any mesh is read or mapped
        InterleavedU8 given = a.has("texture") ? readTexture(a.path("texture"), textureSideFor(size)) : null;
        boolean mapped = !a.has("mesh") && !a.has("unmapped");
        MeshReadResult read = a.has("mesh") ? readMesh(a.path("mesh"), err)
                : mapped ? MappedHead.of(a.has("project") ? a.path("project") : null) : null;
        boolean carriesTexture = read != null && read.texture() != null;
        SceneRenderer.Mode mode = asked != null ? asked
                : a.has("texture") || carriesTexture ? SceneRenderer.Mode.TEXTURED : SceneRenderer.Mode.SHADED;

        Mesh mesh = read != null ? read.mesh() : EmbeddedData.genericHead();
        if (mesh.triangleCount() == 0) throw new CliException(a.get("mesh", "mesh") + ": has no triangles");
        InterleavedU8 texture = null;
        if (mode == SceneRenderer.Mode.TEXTURED) {
            if (!mesh.hasTexCoords()) throw new CliException(a.get("mesh", "mesh") + ": has no texture coordinates (vt), so it cannot be textured; use --mode shaded");
            texture = given != null ? given : Downsample.toFit(carriesTexture ? read.texture() : embeddedPhoto(), textureSideFor(size));
        }

        InterleavedU8 image;
        try {
            Camera camera = new Camera().preset(preset).fit(Bounds.of(mesh), size[0], size[1]);
            image = OffscreenRenderer.render(mesh, texture, camera, mode, a.has("wireframe"), size[0], size[1]);
        } catch (GlUnavailableException e) {
            throw new CliException(e.getMessage(), 1);
        }
        try {
            ImageFiles.writePng(image, outFile);
        } catch (IOException e) {
            throw new CliException("cannot write " + outFile + ": " + describe(e), 1);
        }
        out.println("wrote " + outFile + " (" + size[0] + "x" + size[1] + ", " + mode.name().toLowerCase(Locale.ROOT) + ", "
                + preset.name().toLowerCase(Locale.ROOT).replace('_', '-') + ")");
        return 0;
    }

    static SceneRenderer.Mode mode(String s) throws CliException {
        return switch (s.trim().toLowerCase(Locale.ROOT)) {
            case "shaded" -> SceneRenderer.Mode.SHADED;
            case "textured" -> SceneRenderer.Mode.TEXTURED;
            case "wireframe" -> SceneRenderer.Mode.WIREFRAME;
            default -> throw new CliException("--mode must be shaded, textured or wireframe, got '" + s + "'");
        };
    }

    static Camera.Preset view(String s) throws CliException {
        return switch (s.trim().toLowerCase(Locale.ROOT)) {
            case "front" -> Camera.Preset.FRONT;
            case "side", "left", "left-side" -> Camera.Preset.LEFT_SIDE;
            case "three-quarter", "threequarter", "3/4" -> Camera.Preset.THREE_QUARTER;
            case "back" -> Camera.Preset.BACK;
            case "right", "right-side" -> Camera.Preset.RIGHT_SIDE;
            case "top" -> Camera.Preset.TOP;
            default -> throw new CliException("--view must be front, side, three-quarter, back, right or top, got '" + s + "'");
        };
    }

    static int[] size(String s) throws CliException {
        String[] parts = s.trim().toLowerCase(Locale.ROOT).split("x", -1);
        try {
            if (parts.length != 2) throw new NumberFormatException();
            int w = Integer.parseInt(parts[0].trim()), h = Integer.parseInt(parts[1].trim());
            if (w < 1 || h < 1 || w > MAX_SIDE || h > MAX_SIDE) {
                throw new CliException("--size sides must be 1.." + MAX_SIDE + ", got '" + s + "'");
            }
            return new int[] {w, h};
        } catch (NumberFormatException e) {
            throw new CliException("--size must look like 800x600, got '" + s + "'");
        }
    }

    private static MeshReadResult readMesh(Path p, PrintStream err) throws CliException {
        try {
            MeshReadResult r = MeshIO.readWithWarnings(p);
            for (String w : r.warnings()) err.println("warning: " + w);
            return r;
        } catch (IOException e) {
            throw new CliException(describe(e), 2);
        } catch (IllegalArgumentException e) {
            throw new CliException(p + ": " + e.getMessage(), 2);
        }
    }

    /**
     * The largest texture side worth uploading for an output of {@code size}: twice its larger side,
     * at least {@value #MIN_TEXTURE_SIDE}; a larger texture would only be sampled at a coarser mipmap
     * level, so it is halved once, early, instead of being copied whole into the renderer.
     */
    static int textureSideFor(int[] size) {
        return Math.max(MIN_TEXTURE_SIDE, 2 * Math.max(size[0], size[1]));
    }

    /** See {@link #textureSideFor}. */
    static final int MIN_TEXTURE_SIDE = 2048;

    /** The texture file reduced to at most {@code maxSide} a side while it is decoded. */
    private static InterleavedU8 readTexture(Path p, int maxSide) throws CliException {
        try {
            return TextureFiles.readToFit(p, maxSide).image();
        } catch (IOException e) {
            throw new CliException(describe(e), 2);
        }
    }

    private static InterleavedU8 embeddedPhoto() {
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            return ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        } catch (IOException e) {
            throw new IllegalStateException("embedded photo unreadable: " + e.getMessage(), e);
        }
    }

    /** One line for an I/O failure, naming the file. */
    static String describe(IOException e) {
        if (e instanceof NoSuchFileException n) return n.getFile() + ": no such file";
        if (e instanceof AccessDeniedException d) return d.getFile() + ": permission denied";
        String m = e.getMessage();
        return m == null ? e.getClass().getSimpleName() : m.replace('\n', ' ');
    }
}
