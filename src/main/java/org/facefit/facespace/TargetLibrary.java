package org.facefit.facespace;

import org.facefit.files.InputFiles;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.FileNotFoundException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.zip.GZIPInputStream;
import org.facefit.data.EmbeddedData;

/**
 * The MakeHuman morph targets that make the built-in face population: the region modifiers of
 * {@value #MODIFIERS} for the face groups, the six ethnicity × gender macro targets and a set of
 * CC0 face units, all restricted to the head by a {@link HeadIndexMap}. Read from the jar
 * ({@link #embedded()}) or from a folder laid out like shared/data/makehuman-targets.
 */
public final class TargetLibrary {
    public static final String EMBEDDED_DIR = "/org/facefit/data/makehuman-targets/";
    public static final String MODIFIERS = "modeling_modifiers.json";
    /** The MakeHuman groups whose modifiers shape the face. */
    public static final List<String> GROUPS = List.of("head", "forehead", "eyebrows", "eyes", "nose", "mouth", "chin", "cheek");
    /** Modifiers that move or turn the head as a whole instead of shaping it. */
    public static final Set<String> RIGID = Set.of("head-trans-in|out", "head-trans-down|up", "head-trans-backward|forward",
            "head-angle-in|out");
    public static final List<String> ETHNICITIES = List.of("african", "asian", "caucasian");
    /** The face units used (shapes, not gaze, blink, jaw opening or tongue). */
    public static final List<String> FACE_UNITS = List.of("browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft",
            "browOuterUpRight", "cheekSquintLeft", "cheekSquintRight", "eyeSquintLeft", "eyeSquintRight", "eyeWideLeft", "eyeWideRight",
            "mouthDimpleLeft", "mouthDimpleRight", "mouthPressLeft", "mouthPressRight", "mouthRollLower", "mouthRollUpper",
            "mouthShrugLower", "mouthShrugUpper", "noseSneerLeft", "noseSneerRight");

    /** Where the target files come from. */
    @FunctionalInterface
    public interface Source {
        /** Opens a file by its path relative to the library's root; throws FileNotFoundException when absent. */
        InputStream open(String relative) throws IOException;
    }

    private final List<Modifier> modifiers;
    private final List<MorphTarget> femaleMacros;
    private final List<MorphTarget> maleMacros;
    private final List<MorphTarget> faceUnits;

    private TargetLibrary(List<Modifier> modifiers, List<MorphTarget> femaleMacros, List<MorphTarget> maleMacros,
            List<MorphTarget> faceUnits) {
        this.modifiers = List.copyOf(modifiers);
        this.femaleMacros = List.copyOf(femaleMacros);
        this.maleMacros = List.copyOf(maleMacros);
        this.faceUnits = List.copyOf(faceUnits);
    }

    /** The targets bundled in the jar. */
    public static TargetLibrary embedded() throws IOException {
        return load(rel -> {
            InputStream in = EmbeddedData.class.getResourceAsStream(EMBEDDED_DIR + rel);
            if (in == null) throw new FileNotFoundException("bundled " + rel);
            return in;
        }, HeadIndexMap.embedded());
    }

    /** The targets of a folder laid out like shared/data/makehuman-targets. */
    public static TargetLibrary fromDirectory(Path dir) throws IOException {
        if (!Files.isDirectory(dir)) throw new FileNotFoundException(dir + ": not a folder");
        return load(rel -> {
            Path p = dir.resolve(rel);
            if (!Files.isRegularFile(p)) throw new FileNotFoundException(p.toString());
            return InputFiles.newInputStream(p);
        }, HeadIndexMap.embedded());
    }

    /** Loads every target the population uses. */
    public static TargetLibrary load(Source source, HeadIndexMap map) throws IOException {
        JsonNode groups;
        try (InputStream in = source.open(MODIFIERS)) {
            groups = new ObjectMapper().readTree(in);
        }
        List<Modifier> mods = new ArrayList<>();
        for (JsonNode g : groups) {
            String group = g.path("group").asText();
            if (!GROUPS.contains(group)) continue;
            for (JsonNode m : g.path("modifiers")) {
                String stem = m.path("target").asText();
                if (m.has("min") && m.has("max")) {
                    String lo = m.get("min").asText(), hi = m.get("max").asText();
                    String name = stem + "-" + lo + "|" + hi;
                    if (RIGID.contains(name)) continue;
                    mods.add(new Modifier(group, name, read(source, "targets/" + group + "/" + stem + "-" + lo, map),
                            read(source, "targets/" + group + "/" + stem + "-" + hi, map)));
                } else {
                    mods.add(new Modifier(group, stem, null, read(source, "targets/" + group + "/" + stem, map)));
                }
            }
        }
        List<MorphTarget> female = new ArrayList<>(), male = new ArrayList<>();
        for (String e : ETHNICITIES) {
            female.add(read(source, "targets/macrodetails/" + e + "-female-young", map));
            male.add(read(source, "targets/macrodetails/" + e + "-male-young", map));
        }
        List<MorphTarget> units = new ArrayList<>();
        for (String u : FACE_UNITS) units.add(read(source, "faceunits01/" + u, map));
        return new TargetLibrary(mods, female, male, units);
    }

    private static MorphTarget read(Source source, String stem, HeadIndexMap map) throws IOException {
        InputStream in;
        String name = stem + ".target.gz";
        try {
            in = new GZIPInputStream(source.open(name));
        } catch (FileNotFoundException e) {
            name = stem + ".target";
            in = source.open(name);
        }
        try (InputStream closing = in) {
            return MorphTarget.read(closing, name, map);
        }
    }

    /** The region modifiers, in MakeHuman's order. */
    public List<Modifier> modifiers() { return modifiers; }

    /** The female macro target of each of {@link #ETHNICITIES}. */
    public List<MorphTarget> femaleMacros() { return femaleMacros; }

    /** The male macro target of each of {@link #ETHNICITIES}. */
    public List<MorphTarget> maleMacros() { return maleMacros; }

    /** The face units, in {@link #FACE_UNITS} order. */
    public List<MorphTarget> faceUnits() { return faceUnits; }
}
