package org.facefit.cli;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * The headless command line: dispatches {@code ./facefit COMMAND [...]} to its {@link Command},
 * prints {@code --help}, {@code --version} and each command's usage. Every failure the user can act
 * on prints one line and exits non-zero; an unexpected one prints one line too, and the stack trace
 * only with {@code FACEFIT_DEBUG=1}.
 *
 * <p>The jar's entry point is {@code org.facefit.launch.Launcher}: it opens the desktop application
 * or calls {@link #run(String[], List, PrintStream, PrintStream)} with {@link #commands(Command...)}
 * and the commands it composes from other packages (the {@code teach} command with the stepper's
 * painter). This package never sees the desktop application.
 */
public final class Main {
    private Main() {
    }

    /**
     * Every headless subcommand: the ones of this package, one line each (add new ones here), then
     * {@code composed}, the ones the launcher builds from other packages.
     */
    public static List<Command> commands(Command... composed) {
        List<Command> all = new ArrayList<>(List.of(
                new InfoCommand(),
                new RenderCommand(),
                new MapCommand(),
                new ScannerSimCommand(),
                new ScanCommand(),
                new ScanImportCommand(),
                new FitScanCommand(),
                new FaceSpaceCommand(),
                new MeasureCommand(),
                new FlattenCommand(),
                new CraftCommand(),
                new LandmarksCommand(),
                new NewProjectCommand(),
                new PaintCommand()
        ));
        all.addAll(List.of(composed));
        return all;
    }

    /** Runs the headless command line with this package's own commands; returns the exit code. Used by the tests. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        return run(args, commands(), out, err);
    }

    /** Runs the headless command line with the given commands; returns the exit code. */
    public static int run(String[] args, List<Command> commands, PrintStream out, PrintStream err) {
        Map<String, Command> byName = new TreeMap<>();
        for (Command c : commands) byName.put(c.name(), c);
        if (args.length == 0 || args[0].equals("--help") || args[0].equals("-h") || args[0].equals("help")) {
            out.print(help(byName));
            return 0;
        }
        String first = args[0];
        if (first.equals("--version")) {
            out.println("FaceFit " + version());
            return 0;
        }
        Command c = byName.get(first);
        if (c == null) {
            err.println("facefit: unknown command '" + first + "' (see ./facefit --help)");
            return 2;
        }
        List<String> rest = Arrays.asList(args).subList(1, args.length);
        if (rest.contains("--help") || rest.contains("-h")) {
            out.print(c.usage());
            if (!c.usage().endsWith("\n")) out.println();
            return 0;
        }
        try {
            return c.run(rest, out, err);
        } catch (CliException e) {
            err.println("facefit " + c.name() + ": " + e.getMessage());
            if (debug() && e.getCause() != null) e.printStackTrace(err);
            return e.exitCode();
        } catch (RuntimeException | OutOfMemoryError | StackOverflowError e) {
            err.println("facefit " + c.name() + ": internal error: " + e);
            if (debug()) e.printStackTrace(err);
            return 1;
        }
    }

    static String help(Map<String, Command> byName) {
        StringBuilder sb = new StringBuilder();
        sb.append("FaceFit ").append(version()).append(" — turns a generic 3D head into a particular person's head.\n\n");
        sb.append("Usage:\n  ./facefit                 open the desktop application on the default head and photo\n");
        sb.append("  ./facefit COMMAND [...]   run a job headless (no display needed)\n");
        sb.append("  ./facefit COMMAND --help  the options of one command\n\nCommands:\n");
        for (Command c : byName.values()) {
            sb.append(String.format("  %-14s %s%n", c.name(), c.summary()));
        }
        sb.append("\nSet FACEFIT_DEBUG=1 to see stack traces of internal errors.\n");
        return sb.toString();
    }

    static String version() {
        String v = Main.class.getPackage().getImplementationVersion();
        return v != null ? v : "0.1.0-SNAPSHOT";
    }

    /** True when {@code FACEFIT_DEBUG=1}: internal errors print their stack trace. */
    public static boolean debug() {
        return "1".equals(System.getenv("FACEFIT_DEBUG"));
    }
}
