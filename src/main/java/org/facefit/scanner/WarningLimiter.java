package org.facefit.scanner;

/**
 * A listener in front of another that passes the first {@link #SHOWN} warnings (sanitised, see
 * {@link ScannerText}) and then only counts them: a line spewing garbage gives a screenful, not
 * megabytes. {@link #summary} tells how many were held back.
 */
final class WarningLimiter implements ScanListener {
    /** Warnings shown one by one before the rest are only counted. */
    static final int SHOWN = 20;

    private final ScanListener next;
    private int count;

    WarningLimiter(ScanListener next) {
        this.next = next;
    }

    @Override
    public void stateChanged(ScannerClient.State state) {
        next.stateChanged(state);
    }

    @Override
    public void progress(int done, int total) {
        next.progress(done, total);
    }

    @Override
    public void warning(String message) {
        count++;
        if (count <= SHOWN) next.warning(ScannerText.sanitize(message));
    }

    /** Passes one line with the number of warnings held back since the last summary, if any. */
    void summary() {
        if (count > SHOWN) next.warning((count - SHOWN) + " more warning(s) like these not shown (" + count + " in all)");
        count = 0;
    }
}
