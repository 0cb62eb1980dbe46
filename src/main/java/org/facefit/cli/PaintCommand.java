package org.facefit.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.facefit.files.AtomicFiles;
import org.facefit.files.OutputFolder;
import org.facefit.image.io.ImageFiles;
import org.facefit.paint.AnalogyInputException;
import org.facefit.paint.AnalogyMonitor;
import org.facefit.paint.job.FacePaint;
import org.facefit.paint.job.FacePaints;
import org.facefit.paint.job.PaintExample;
import org.facefit.paint.job.PaintFace;
import org.facefit.paint.job.PaintInputException;
import org.facefit.paint.job.PaintSettings;
import org.facefit.paint.job.PaintedFace;
import org.facefit.teach.paint.PaintStagePictures;

/**
 * {@code ./facefit paint}: paints a face's texture from an example photo by facial texture analogies (crafting
 * paper §4) and writes the texture, the textured face (OBJ/MTL, glb), renders, the component masks and a summary.
 */
public final class PaintCommand implements Command {
    /** Exit code when the example photo holds no face (as {@code map --photo}). */
    static final int NO_FACE_EXIT = PhotoSuggestion.NO_FACE_EXIT;

    @Override
    public String name() {
        return "paint";
    }

    @Override
    public String summary() {
        return "paint a face's texture from an example photo (image analogies per face component)";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit paint [--example P.json|PHOTO] [--face F.obj | --craft DIR] --out DIR

                Paints the face's texture from the example photo, the colour palette: one image analogy
                per face component (eyes, eyebrows, nose, mouth, forehead, cheeks, chin) between the
                photo's portrait A, the photo A', the face's portrait B and the painting B', the
                components blended, the painting baked into the face's texture (docs/paint.md).

                --example   a photo, or a project (.facefit.json) whose texture is the photo;
                            default: the embedded portrait. No face on it: exit 3
                --face      a face with the reference face's topology (OBJ, PLY, glTF...); default:
                            the standard face
                --craft     a ./facefit craft output folder: its face.obj (instead of --face)
                --size      texture side in pixels (default 1024)
                --portrait  side of the portraits the analogies run on (default 256)
                --seed      seed of the nearest-neighbour search (default 1): equal seeds, equal bytes
                --teach DIR also write the painting's stages as PNGs (teach-paint-N-stage-COMPONENT.png)
                --no-render skip the renders (no OpenGL needed)
                --out       the folder, written as a whole: texture.png, face.obj + face.mtl, face.glb,
                            front.png, three-quarter.png, a.png a-prime.png b.png b-prime.png (the
                            portraits and the blended painting), mask-photo-NAME.png and
                            mask-face-NAME.png per component, summary.json (sizes, seed, per-component
                            pixels and milliseconds, progress reports)

                Exit codes: 0 done, 1 unwritable output or no OpenGL for the renders, 2 bad arguments
                or unreadable files, 3 no face on the example photo.
                """;
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("example").option("face").option("craft").option("out").option("size").option("portrait")
                .option("seed").option("teach").flag("no-render").parse(args);
        if (!a.positional().isEmpty()) {
            throw new CliException("unexpected argument '" + a.positional().get(0) + "' (see ./facefit paint --help)");
        }
        Path outDir = Path.of(a.require("out"));
        if (a.has("face") && a.has("craft")) throw new CliException("--face and --craft exclude each other (see ./facefit paint --help)");
        int size = a.intValue("size", 1024, PaintSettings.MIN_SIZE, PaintSettings.MAX_TEXTURE);
        int portrait = a.intValue("portrait", 256, PaintSettings.MIN_SIZE, PaintSettings.MAX_PORTRAIT);
        long seed;
        try {
            seed = Long.parseLong(a.get("seed", "1").trim());
        } catch (NumberFormatException e) {
            throw new CliException("--seed needs a whole number, got '" + a.get("seed", "") + "'");
        }
        a.requireOutputNotInput("out", "example", "face", "craft");
        a.requireOutputNotInput("teach", "example", "face", "craft");
        PaintSettings settings = PaintSettings.defaults();
        settings = new PaintSettings(size, portrait, settings.analogy()).withSeed(seed);
        PaintExample example;
        PaintFace face;
        try {
            example = a.has("example") ? PaintExample.read(a.path("example")) : PaintExample.embedded();
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 2);
        } catch (PaintInputException e) {
            throw new CliException(e.getMessage(), NO_FACE_EXIT);
        }
        try {
            face = a.has("craft") ? PaintFace.readCraft(a.path("craft"))
                    : a.has("face") ? PaintFace.read(a.path("face")) : PaintFace.standard();
        } catch (IOException e) {
            throw new CliException(RenderCommand.describe(e), 2);
        } catch (PaintInputException e) {
            throw new CliException(e.getMessage(), 2);
        }
        FacePaint painter = FacePaints.standard();
        ProgressLog log = new ProgressLog();
        long t0 = System.nanoTime();
        PaintedFace p;
        try {
            p = painter.paint(example, face, settings, log);
        } catch (AnalogyInputException | PaintInputException e) {
            throw new CliException(example.name() + ": cannot paint: " + e.getMessage(), 2);
        }
        double totalMs = (System.nanoTime() - t0) / 1e6;
        ObjectNode summary = summary(example, face, painter, settings, p, totalMs, log);
        OutputFolder folder;
        try {
            folder = OutputFolder.begin(outDir);
        } catch (IOException e) {
            throw new CliException("cannot create " + outDir + ": " + RenderCommand.describe(e), 1);
        }
        boolean rendered = false;
        try (folder) {
            Path dir = folder.dir();
            PaintOutputs.write(p, dir);
            if (!a.has("no-render")) rendered = PaintOutputs.renders(p, dir, err);
            summary.put("rendered", rendered);
            AtomicFiles.write(dir.resolve("summary.json"), (summary.toPrettyString() + "\n").getBytes(StandardCharsets.UTF_8), true);
            folder.commit();
        } catch (IOException e) {
            throw new CliException("cannot write into " + outDir + ": " + RenderCommand.describe(e), 1);
        }
        if (a.has("teach")) {
            Path teach = a.path("teach");
            try (OutputFolder tf = OutputFolder.begin(teach)) {
                List<Path> files = PaintStagePictures.exportAll(p, tf.dir());
                tf.commit();
                out.println("wrote " + files.size() + " stage pictures to " + teach);
            } catch (IOException e) {
                throw new CliException("cannot write into " + teach + ": " + RenderCommand.describe(e), 1);
            }
        }
        out.printf(Locale.ROOT, "painted %s from %s: %d components, %.1f s; wrote texture.png, face.obj, face.glb%s to %s%n",
                face.name(), example.name(), p.components().size(), totalMs / 1000, rendered ? ", renders" : "", outDir);
        return 0;
    }

    private static ObjectNode summary(PaintExample ex, PaintFace face, FacePaint painter, PaintSettings s, PaintedFace p, double totalMs,
            ProgressLog log) {
        ObjectNode o = new ObjectMapper().createObjectNode();
        o.put("example", ex.name());
        o.put("face", face.name());
        o.put("method", painter.describe());
        o.put("textureSize", s.textureSize());
        o.put("portraitSize", s.portraitSize());
        o.put("seed", s.analogy().seed());
        o.put("totalMs", totalMs);
        o.put("bakeMs", p.bakeMillis());
        o.put("progressReports", log.reports);
        o.put("largestReportGapMs", log.largestGapMs());
        ArrayNode cs = o.putArray("components");
        for (PaintedFace.Component c : p.components()) {
            ObjectNode n = cs.addObject();
            n.put("name", c.name());
            n.put("sourcePixels", count(c.sourceMask().data));
            n.put("targetPixels", count(c.analogy().target().data));
            n.put("ms", c.millis());
            n.put("coherentFraction", c.analogy().coherentFraction());
        }
        return o;
    }

    private static int count(byte[] mask) {
        int n = 0;
        for (byte b : mask) if (b != 0) n++;
        return n;
    }

    /** Counts progress reports and the largest gap between two (the start included). */
    private static final class ProgressLog implements AnalogyMonitor {
        private long last = System.nanoTime(), gap;
        private int reports;

        @Override
        public void progress(long done, long total) {
            long now = System.nanoTime();
            gap = Math.max(gap, now - last);
            last = now;
            reports++;
        }

        @Override
        public boolean cancelled() {
            return false;
        }

        double largestGapMs() {
            return gap / 1e6;
        }
    }
}
