package org.facefit.project;

import java.io.IOException;

/**
 * A project file that cannot be read: a JSON syntax error (with line and column), a missing or
 * invalid field (with its JSON path, e.g. {@code $.correspondences[3].texture}), or a format version
 * newer than this FaceFit reads. {@link #getMessage()} is one line naming the file.
 */
public final class ProjectFormatException extends IOException {
    private final String file;
    private final String jsonPath;
    private final int line, column;

    public ProjectFormatException(String file, String jsonPath, int line, int column, String problem) {
        super(format(file, jsonPath, line, column, problem));
        this.file = file;
        this.jsonPath = jsonPath;
        this.line = line;
        this.column = column;
    }

    private static String format(String file, String jsonPath, int line, int column, String problem) {
        StringBuilder b = new StringBuilder(file);
        if (line > 0) b.append(':').append(line).append(':').append(column);
        b.append(": ");
        if (jsonPath != null) b.append(jsonPath).append(": ");
        return b.append(problem).toString();
    }

    public String file() { return file; }
    /** The JSON path of the bad field, or null for a syntax error or an unreadable file. */
    public String jsonPath() { return jsonPath; }
    /** 1-based line of a syntax error, or 0. */
    public int line() { return line; }
    /** 1-based column of a syntax error, or 0. */
    public int column() { return column; }
}
