package org.facefit.scanner;

/** A scan that cannot go on: one line for the operator (what, where in the stream, what to do). */
public class ScannerException extends Exception {
    public ScannerException(String message) {
        super(message);
    }

    public ScannerException(String message, Throwable cause) {
        super(message, cause);
    }
}
