package org.facefit.cli;

import java.io.PrintStream;
import java.util.List;

/**
 * One headless subcommand of {@code ./facefit}. Implementations report bad arguments or files by
 * throwing {@link CliException} with a one-line message; {@link Main} prints it and exits non-zero.
 */
public interface Command {
    /** The word after {@code ./facefit}, e.g. {@code info}. */
    String name();

    /** One line for {@code ./facefit --help}. */
    String summary();

    /** The full text of {@code ./facefit NAME --help}: usage line and every option. */
    String usage();

    /**
     * Runs the command.
     *
     * @param args the arguments after the command name
     * @return the process exit code (0 = success)
     */
    int run(List<String> args, PrintStream out, PrintStream err) throws CliException;
}
