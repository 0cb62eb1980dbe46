package org.facefit.image.io;

import java.io.IOException;

/** An image file that cannot be decoded: file, byte offset (or -1) and problem, as one line. */
public class ImageFormatException extends IOException {
    private final String file;
    private final long byteOffset;
    private final String problem;

    public ImageFormatException(String file, long byteOffset, String problem) {
        super(file + (byteOffset >= 0 ? ", byte " + byteOffset : "") + ": " + problem);
        this.file = file;
        this.byteOffset = byteOffset;
        this.problem = problem;
    }

    public String file() { return file; }
    /** 0-based byte offset of the problem in the file, or -1. */
    public long byteOffset() { return byteOffset; }
    public String problem() { return problem; }
}
