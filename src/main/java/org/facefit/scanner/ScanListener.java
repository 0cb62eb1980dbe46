package org.facefit.scanner;

/**
 * Hears what a {@link ScannerClient} does. All methods are called on the client's thread and have
 * empty defaults, so a listener overrides only what it shows.
 */
public interface ScanListener {
    /** The client entered {@code state}. */
    default void stateChanged(ScannerClient.State state) {
    }

    /** {@code done} of {@code total} steps are stored on disk. */
    default void progress(int done, int total) {
    }

    /** A framing error, lost frame or retry — the scan goes on. */
    default void warning(String message) {
    }

    /** No-op listener. */
    ScanListener NONE = new ScanListener() {
    };
}
