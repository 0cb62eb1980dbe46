package org.facefit.mesh.io;

import org.facefit.files.InputFiles;
import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.facefit.mesh.Material;

/**
 * Reads Wavefront MTL material libraries: {@code newmtl}, {@code Kd r g b} and {@code map_Kd} with
 * its options ({@code -s u v w}, {@code -o u v w}, {@code -t}, {@code -mm base gain}, {@code -bm},
 * {@code -blendu on}, …) before the file name; the file name is the rest of the statement, so names
 * with spaces work. Other statements (Ka, Ks, Ns, d, illum, other maps) are skipped. Same lexical rules
 * as {@link ObjReader} (shared {@link ObjLexer}). A {@code newmtl} without a name is skipped with a
 * warning (with its statements); other problems are errors, which {@link ObjReader} turns into a
 * warning that skips the library.
 */
public final class MtlReader {
    /** Materials plus warnings. */
    public record Result(List<Material> materials, List<String> warnings) {
    }

    private MtlReader() {
    }

    public static List<Material> read(Path file) throws IOException {
        return readWithWarnings(file).materials();
    }

    public static Result readWithWarnings(Path file) throws IOException {
        try (InputStream in = new BufferedInputStream(InputFiles.newInputStream(file))) {
            return readWithWarnings(in, file.toString());
        }
    }

    /** Reads MTL from a stream (not closed); {@code name} appears in messages. */
    public static Result readWithWarnings(InputStream in, String name) throws IOException {
        ObjLexer lex = new ObjLexer(in, name);
        List<Material> out = new ArrayList<>();
        List<String> warnings = new ArrayList<>();
        String current = null;
        double[] kd = null;
        String map = null;
        boolean unnamed = false; // inside a 'newmtl' without a name: its statements are skipped
        StatementCursor c = new StatementCursor(lex);
        while (lex.next()) {
            c.pos = 0;
            if (!c.token()) continue;
            if (c.is("newmtl")) {
                if (current != null) out.add(new Material(current, kd, map));
                current = c.rest();
                unnamed = current.isEmpty();
                if (unnamed) {
                    warnings.add(name + ", line " + lex.line + ": 'newmtl' without a name; that material is skipped");
                    current = null;
                }
                kd = null;
                map = null;
            } else if (unnamed) {
                continue;
            } else if (c.is("Kd")) {
                if (current == null) throw MeshFormatException.atLine(name, lex.line, "'Kd' before any 'newmtl'");
                double[] rgb = new double[3];
                int k = 0;
                while (c.token()) {
                    if (k == 0 && (c.is("spectral") || c.is("xyz"))) {
                        warnings.add(name + ", line " + lex.line + ": 'Kd " + c.text() + "' is not supported; default colour used");
                        rgb = null;
                        break;
                    }
                    if (k == 3) throw MeshFormatException.atLine(name, lex.line, "'Kd' has more than 3 numbers");
                    rgb[k++] = c.number(name, "'Kd' value");
                }
                if (rgb != null) {
                    if (k == 1) rgb[1] = rgb[2] = rgb[0];
                    else if (k != 3) throw MeshFormatException.atLine(name, lex.line, "'Kd' needs 3 numbers, got " + k);
                    kd = rgb;
                }
            } else if (c.is("map_Kd")) {
                if (current == null) throw MeshFormatException.atLine(name, lex.line, "'map_Kd' before any 'newmtl'");
                map = textureFile(c, name, lex.line);
            }
        }
        if (current != null) out.add(new Material(current, kd, map));
        return new Result(out, warnings);
    }

    /** Skips map options and returns the file name (the rest of the statement). */
    private static String textureFile(StatementCursor c, String name, long line) throws MeshFormatException {
        while (true) {
            int save = c.pos;
            if (!c.token()) throw MeshFormatException.atLine(name, line, "'map_Kd' without a file name");
            String opt = c.text();
            int fixed;
            switch (opt) {
                case "-blendu", "-blendv", "-cc", "-clamp", "-bm", "-boost", "-texres", "-imfchan", "-type" -> fixed = 1;
                case "-mm" -> fixed = 2;
                case "-o", "-s", "-t" -> fixed = -3;
                default -> fixed = 0;
            }
            if (fixed == 0) {
                c.pos = save;
                String f = c.rest();
                if (f.isEmpty()) throw MeshFormatException.atLine(name, line, "'map_Kd' without a file name");
                return f;
            }
            if (fixed > 0) {
                for (int i = 0; i < fixed; i++) {
                    if (!c.token()) throw MeshFormatException.atLine(name, line, "'map_Kd' option " + opt + " needs " + fixed + " value(s)");
                }
            } else {
                // 1 to 3 numbers: consume tokens while they are numbers
                int k = 0;
                while (k < 3) {
                    int s = c.pos;
                    if (!c.token()) break;
                    if (Double.isNaN(AsciiNumbers.parseDouble(c.lex.buf, c.ts, c.te))) {
                        c.pos = s;
                        break;
                    }
                    k++;
                }
                if (k == 0) throw MeshFormatException.atLine(name, line, "'map_Kd' option " + opt + " needs a number");
            }
        }
    }

    /**
     * Finds an {@code mtllib} file: first the whole argument as one file name (names with spaces), then
     * each space-separated name (the statement may list several). Returns null if none exists.
     */
    /**
     * Whether {@code lib} names a file in {@code folder} or below it: an absolute path or one that
     * climbs out ({@code ../../etc/passwd}) is not followed; an OBJ from elsewhere must not make
     * FaceFit read files it was not given.
     */
    static boolean staysInside(Path folder, String lib) {
        try {
            Path base = folder.toAbsolutePath().normalize();
            return base.resolve(lib).normalize().startsWith(base);
        } catch (InvalidPathException e) {
            return true;   // resolve() reports it as not found
        }
    }

    static Path resolve(Path folder, String lib) {
        try {
            Path whole = folder.resolve(lib);
            if (Files.isRegularFile(whole)) return whole;
            for (String part : lib.split("\\s+")) {
                Path p = folder.resolve(part);
                if (Files.isRegularFile(p)) return p;
            }
        } catch (InvalidPathException e) {
            return null;
        }
        return null;
    }
}
