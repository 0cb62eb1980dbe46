package org.facefit.paint;

/**
 * Progress and cancellation of a synthesis. {@link #progress} is called from the synthesising thread at least
 * every {@link ImageAnalogy#REPORT_EVERY_PIXELS} synthesised pixels (well under a second on this machine);
 * {@link #cancelled} is asked at the same moments.
 */
public interface AnalogyMonitor {
    /** A monitor that ignores progress and never cancels. */
    AnalogyMonitor NONE = new AnalogyMonitor() {
        @Override
        public void progress(long done, long total) {
        }

        @Override
        public boolean cancelled() {
            return false;
        }
    };

    /** {@code done} of {@code total} target pixels over all pyramid levels are synthesised. */
    void progress(long done, long total);

    /** True when the synthesis should stop with an {@link AnalogyCancelledException}. */
    boolean cancelled();
}
