package org.facefit.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * A small parser for {@code --name value}, {@code --name=value} and {@code --flag} arguments plus
 * positional ones. Declare the known options first; anything else is a {@link CliException}.
 */
public final class Args {
    private final String command;
    private final Set<String> valued = new LinkedHashSet<>();
    private final Set<String> flags = new LinkedHashSet<>();
    private final Map<String, String> values = new HashMap<>();
    private final Set<String> setFlags = new LinkedHashSet<>();
    private final List<String> positional = new ArrayList<>();

    public Args(String command) {
        this.command = command;
    }

    /** Declares an option that takes a value, e.g. {@code "out"} for {@code --out X}. */
    public Args option(String name) {
        valued.add(name);
        return this;
    }

    /** Declares an option without value, e.g. {@code "wireframe"}. */
    public Args flag(String name) {
        flags.add(name);
        return this;
    }

    public Args parse(List<String> args) throws CliException {
        for (int i = 0; i < args.size(); i++) {
            String a = args.get(i);
            if (a.startsWith("--") && a.length() > 2) {
                String name = a.substring(2);
                String value = null;
                int eq = name.indexOf('=');
                if (eq >= 0) {
                    value = name.substring(eq + 1);
                    name = name.substring(0, eq);
                }
                if (values.containsKey(name) || setFlags.contains(name)) {
                    throw new CliException("option --" + name + " is given twice (give it once)");
                }
                if (flags.contains(name)) {
                    if (value != null) throw new CliException("option --" + name + " takes no value");
                    setFlags.add(name);
                } else if (valued.contains(name)) {
                    if (value == null) {
                        if (i + 1 >= args.size()) throw new CliException("option --" + name + " needs a value");
                        value = args.get(++i);
                    }
                    if (value.isBlank()) throw new CliException("option --" + name + " needs a value, got an empty one");
                    values.put(name, value);
                } else {
                    throw new CliException("unknown option --" + name + " (see ./facefit " + command + " --help)");
                }
            } else {
                positional.add(a);
            }
        }
        return this;
    }

    public boolean has(String flag) {
        return setFlags.contains(flag) || values.containsKey(flag);
    }

    public String get(String name, String fallback) {
        return values.getOrDefault(name, fallback);
    }

    public String require(String name) throws CliException {
        String v = values.get(name);
        if (v == null) throw new CliException("option --" + name + " is required (see ./facefit " + command + " --help)");
        return v;
    }

    public Path path(String name) {
        String v = values.get(name);
        return v == null ? null : Path.of(v);
    }

    public int intValue(String name, int fallback, int min, int max) throws CliException {
        String v = values.get(name);
        if (v == null) return fallback;
        try {
            int n = Integer.parseInt(v.trim());
            if (n < min || n > max) throw new CliException("--" + name + " must be between " + min + " and " + max + ", got " + n);
            return n;
        } catch (NumberFormatException e) {
            throw new CliException("--" + name + " needs a whole number, got '" + v + "'");
        }
    }

    public double doubleValue(String name, double fallback) throws CliException {
        String v = values.get(name);
        if (v == null) return fallback;
        try {
            double d = Double.parseDouble(v.trim());
            if (!Double.isFinite(d)) throw new NumberFormatException();
            return d;
        } catch (NumberFormatException e) {
            throw new CliException("--" + name + " needs a number, got '" + v + "'");
        }
    }

    /**
     * Refuses an output file that is one of the inputs (the same file, whatever the spelling or link),
     * so that a command never replaces what it reads.
     */
    public void requireOutputNotInput(String outOption, String... inputOptions) throws CliException {
        Path out = path(outOption);
        if (out == null) return;
        for (String in : inputOptions) {
            Path p = path(in);
            if (p != null && sameFile(out, p)) {
                throw new CliException("--" + outOption + " " + out + " is the input --" + in + " " + p
                        + "; writing it would replace the input (choose another output)");
            }
        }
    }

    static boolean sameFile(Path a, Path b) {
        try {
            if (Files.exists(a) && Files.exists(b)) return Files.isSameFile(a, b);
        } catch (IOException e) {
            // fall through to comparing the spelling
        }
        return a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize());
    }

    public List<String> positional() {
        return positional;
    }
}
