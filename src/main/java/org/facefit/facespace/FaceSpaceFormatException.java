package org.facefit.facespace;

import java.io.IOException;

/** A face-space file that cannot be read; the message names the file and the byte offset. */
public final class FaceSpaceFormatException extends IOException {
    private final long offset;

    public FaceSpaceFormatException(String file, long offset, String problem) {
        super(file + ": at byte " + offset + ": " + problem);
        this.offset = offset;
    }

    /** The byte offset where the problem was found. */
    public long offset() { return offset; }
}
