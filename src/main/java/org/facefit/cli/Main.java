package org.facefit.cli;

import java.io.PrintStream;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * The entry point of {@code facefit.jar}. With no arguments it opens the desktop application; with a
 * subcommand it runs that job headless. Every failure the user can act on prints one line and exits
 * non-zero; an unexpected one prints one line too, and the stack trace only with {@code FACEFIT_DEBUG=1}.
 */
public final class Main {
    private Main() {
    }

    /** Every subcommand. Add new ones here. */
    static List<Command> commands() {
        return List.of(
                // subcommands are registered here, one line each
                new InfoCommand(),
                new RenderCommand(),
                new MapCommand(),
                new ScannerSimCommand(),
                new ScanCommand(),
                new ScanImportCommand(),
                new FitScanCommand(),
                new FaceSpaceCommand(),
                new MeasureCommand(),
                new org.facefit.ui.teach.TeachCommand()
        );
    }

    public static void main(String[] args) {
        int code = run(args, System.out, System.err);
        if (code != 0 || args.length > 0) {
            System.exit(code);
        }
    }

    /** Runs FaceFit with the given arguments; returns the exit code. Used by the tests, too. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        Map<String, Command> byName = new TreeMap<>();
        for (Command c : commands()) byName.put(c.name(), c);
        if (args.length == 0 || args[0].equals("gui") || args[0].equals("open")) {
            return launchGui(Arrays.asList(args).subList(Math.min(1, args.length), args.length), err);
        }
        String first = args[0];
        if (first.equals("--help") || first.equals("-h") || first.equals("help")) {
            out.print(help(byName));
            return 0;
        }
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

    private static int launchGui(List<String> files, PrintStream err) {
        try {
            Class<?> app = Class.forName("org.facefit.ui.FaceFitApp");
            app.getMethod("launch", List.class).invoke(null, files);
            return 0;
        } catch (ClassNotFoundException e) {
            err.println("facefit: this build has no desktop application yet (see ./facefit --help)");
            return 1;
        } catch (ReflectiveOperationException e) {
            Throwable cause = e.getCause() != null ? e.getCause() : e;
            err.println("facefit: could not open the application: " + cause.getMessage());
            if (debug()) cause.printStackTrace(err);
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

    static boolean debug() {
        return "1".equals(System.getenv("FACEFIT_DEBUG"));
    }
}
