package org.facefit.mesh.io;

import java.io.IOException;
import java.nio.file.Path;

/**
 * A mesh file that cannot be read, with where and why: the file, the line (text formats) or byte
 * offset (binary formats), and the problem, ready to show to a user as one line.
 */
public class MeshFormatException extends IOException {
    private final String file;
    private final long line;
    private final long byteOffset;
    private final String problem;

    private MeshFormatException(String file, long line, long byteOffset, String problem) {
        super(format(file, line, byteOffset, problem));
        this.file = file;
        this.line = line;
        this.byteOffset = byteOffset;
        this.problem = problem;
    }

    /** A problem on a given 1-based line of a text file. */
    public static MeshFormatException atLine(String file, long line, String problem) {
        return new MeshFormatException(file, line, -1, problem);
    }

    /** A problem at a given byte offset of a binary file. */
    public static MeshFormatException atByte(String file, long byteOffset, String problem) {
        return new MeshFormatException(file, -1, byteOffset, problem);
    }

    /** A problem with the file as a whole. */
    public static MeshFormatException inFile(String file, String problem) {
        return new MeshFormatException(file, -1, -1, problem);
    }

    public static String name(Path p) {
        return p == null ? "<stream>" : p.toString();
    }

    private static String format(String file, long line, long byteOffset, String problem) {
        StringBuilder sb = new StringBuilder(file);
        if (line >= 0) sb.append(", line ").append(line);
        if (byteOffset >= 0) sb.append(", byte ").append(byteOffset);
        return sb.append(": ").append(problem).toString();
    }

    public String file() { return file; }
    /** 1-based line, or -1. */
    public long line() { return line; }
    /** 0-based byte offset, or -1. */
    public long byteOffset() { return byteOffset; }
    public String problem() { return problem; }
}
