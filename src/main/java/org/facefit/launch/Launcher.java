package org.facefit.launch;

import java.io.PrintStream;
import java.lang.reflect.InvocationTargetException;
import java.util.Arrays;
import java.util.List;

import org.facefit.cli.Command;
import org.facefit.cli.Main;
import org.facefit.cli.TeachCommand;
import org.facefit.ui.FaceFitApp;
import org.facefit.ui.teach.StageExporter;

/**
 * The entry point of {@code facefit.jar} ({@code ./facefit}), and the only class that sees both the
 * headless command line ({@code org.facefit.cli}) and the desktop application ({@code org.facefit.ui}).
 * With no arguments, or {@code gui FILE...}, it opens the application ({@link FaceFitApp#launch});
 * otherwise it runs the command line ({@link Main#run(String[], List, PrintStream, PrintStream)}) on
 * cli's own commands plus the ones composed here: the {@code teach} command, whose stage pictures
 * are painted by the stepper's Java2D painter ({@link StageExporter}), handed to cli as a
 * {@link TeachCommand.Exporter} so that cli never imports ui.
 */
public final class Launcher {
    private Launcher() {
    }

    public static void main(String[] args) {
        // Exit as soon as the work is done: after the window closed, pools and timers (autosave, drag and
        // untangle workers, AWT's own shutdown) would otherwise keep the JVM alive for seconds.
        int code = run(args, System.out, System.err);
        if (code == 0 && isGui(args)) FaceFitApp.haltAfterQuit(code);
        System.exit(code);
    }

    /** Runs FaceFit with the given arguments; returns the exit code (the application's once its window closed). */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        if (isGui(args)) {
            return launchGui(Arrays.asList(args).subList(Math.min(1, args.length), args.length), err);
        }
        return Main.run(args, commands(), out, err);
    }

    private static boolean isGui(String[] args) {
        return args.length == 0 || args[0].equals("gui") || args[0].equals("open");
    }

    /** The command line's commands with the ones composed here. */
    static List<Command> commands() {
        return Main.commands(new TeachCommand(StageExporter::exportAll));
    }

    private static int launchGui(List<String> files, PrintStream err) {
        try {
            FaceFitApp.launch(files);
            return 0;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            err.println("facefit: interrupted while the application was open");
            return 1;
        } catch (InvocationTargetException | RuntimeException e) {
            Throwable cause = e instanceof InvocationTargetException && e.getCause() != null ? e.getCause() : e;
            err.println("facefit: could not open the application: " + cause.getMessage());
            if (Main.debug()) cause.printStackTrace(err);
            return 1;
        }
    }
}
