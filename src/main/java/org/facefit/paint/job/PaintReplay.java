package org.facefit.paint.job;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Map;
import org.facefit.paint.AnalogyMonitor;
import org.facefit.paint.AnalogyParams;
import org.facefit.project.Project;
import org.facefit.project.ProjectPainting;

/**
 * A saved painting painted again from what the project keeps of it ({@link ProjectPainting}: the example's source, the
 * face's positions, the method, the options and seed), for its teaching stages (crafting paper §4): the painting is
 * deterministic for a seed, so the repeat gives the same A, A′, B, searches and B′ as the session that painted it,
 * which the project does not store. {@link #differingTexels} tells whether the repeat matches the saved texture
 * (it does not when the example photo or the painting code changed since).
 *
 * <p>Calling order: 1. {@link #of(Project)} (bad or missing inputs: a {@link PaintInputException} naming them)
 * 2. {@link #paint(AnalogyMonitor)} (seconds: off the event thread) 3. {@link #differingTexels(PaintedFace)}.
 */
public final class PaintReplay {
    private final ProjectPainting saved;
    private final Path example;
    private final FacePaint method;
    private final PaintSettings settings;

    private PaintReplay(ProjectPainting saved, Path example, FacePaint method, PaintSettings settings) {
        this.saved = saved;
        this.example = example;
        this.method = method;
        this.settings = settings;
    }

    /** The repeat of {@code project}'s painting; none, or a record that misses inputs, is a {@link PaintInputException}. */
    public static PaintReplay of(Project project) {
        ProjectPainting p = project.painting().orElseThrow(() -> new PaintInputException("the project has no painting"));
        Path example = Project.EMBEDDED_PORTRAIT.equals(p.example()) ? null : project.resolve(p.example());
        if (example == null && !Project.EMBEDDED_PORTRAIT.equals(p.example())) {
            throw new PaintInputException("the painting's example " + p.example() + " is not a photo file");
        }
        return new PaintReplay(p, example, method(p.method()), settings(p.options()));
    }

    /** The painting repeated, every intermediate image with it. */
    public PaintedFace paint(AnalogyMonitor monitor) throws IOException {
        PaintExample e = example == null ? PaintExample.embedded() : PaintExample.read(example);
        PaintFace crafted = PaintFace.crafted(saved.positions());
        return method.paint(e, new PaintFace(saved.face(), crafted.mesh(), crafted.reference()), settings, monitor);
    }

    /** The saved painting this repeats. */
    public ProjectPainting saved() { return saved; }

    /** Texels of {@code repeat}'s texture that differ from the saved texture (all of them when the sizes differ). */
    public long differingTexels(PaintedFace repeat) {
        InterleavedU8 a = SavedPaintings.texture(saved), b = repeat.texture();
        if (a.width != b.width || a.height != b.height) return (long) Math.max(a.width * a.height, b.width * b.height);
        long n = 0;
        for (int y = 0; y < a.height; y++) {
            for (int x = 0; x < a.width; x++) {
                for (int c = 0; c < 3; c++) {
                    if (a.getBand(x, y, c) != b.getBand(x, y, c)) {
                        n++;
                        break;
                    }
                }
            }
        }
        return n;
    }

    /** The painting method named by {@code described} ({@link FacePaint#describe()}). */
    static FacePaint method(String described) {
        for (FacePaint f : new FacePaint[] {FacePaints.standard(), FacePaints.ellipses()}) {
            if (f.describe().equals(described)) return f;
        }
        throw new PaintInputException("the painting was made by \"" + described + "\", which this version cannot repeat");
    }

    /** The sizes and analogy parameters from the saved options (the inverse of {@link SavedPaintings#options}). */
    static PaintSettings settings(Map<String, Object> o) {
        try {
            AnalogyParams a = new AnalogyParams((int) number(o, "levels"), (int) number(o, "fineSize"), (int) number(o, "coarseSize"),
                    real(o, "kappa"), (int) number(o, "searchNodes"), (int) number(o, "trees"), number(o, "seed"),
                    flag(o, "remapLuminance"), colour(o), (int) numberOr(o, "candidates", 1), realOr(o, "reuse", 0));
            return new PaintSettings((int) number(o, "textureSize"), (int) number(o, "portraitSize"), a);
        } catch (PaintInputException e) {
            throw e;
        } catch (IllegalArgumentException e) {
            throw new PaintInputException("the painting's options: " + e.getMessage());
        }
    }

    private static Object option(Map<String, Object> o, String name) {
        Object v = o.get(name);
        if (v == null) throw new PaintInputException("the painting's options do not give its " + name + ": paint again to see the stages");
        return v;
    }

    private static long number(Map<String, Object> o, String name) {
        if (option(o, name) instanceof Number n && n.doubleValue() == Math.rint(n.doubleValue())) return n.longValue();
        throw new PaintInputException("the painting's option " + name + " is not a whole number: " + o.get(name));
    }

    /** An option that paintings saved before it existed lack: {@code absent} is how those were made. */
    private static long numberOr(Map<String, Object> o, String name, long absent) {
        return o.containsKey(name) ? number(o, name) : absent;
    }

    private static double realOr(Map<String, Object> o, String name, double absent) {
        return o.containsKey(name) ? real(o, name) : absent;
    }

    private static double real(Map<String, Object> o, String name) {
        if (option(o, name) instanceof Number n) return n.doubleValue();
        throw new PaintInputException("the painting's option " + name + " is not a number: " + o.get(name));
    }

    private static boolean flag(Map<String, Object> o, String name) {
        if (option(o, name) instanceof Boolean b) return b;
        throw new PaintInputException("the painting's option " + name + " is not true or false: " + o.get(name));
    }

    private static AnalogyParams.ColourMode colour(Map<String, Object> o) {
        try {
            return AnalogyParams.ColourMode.valueOf(String.valueOf(option(o, "colour")));
        } catch (IllegalArgumentException e) {
            throw new PaintInputException("the painting's option colour is not one of COPY_EXAMPLE, KEEP_TARGET_CHROMA: "
                    + o.get("colour"));
        }
    }
}
