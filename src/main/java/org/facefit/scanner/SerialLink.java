package org.facefit.scanner;

import java.io.Closeable;
import java.io.IOException;

/**
 * A byte pipe to a scanner: a serial port ({@link JSerialCommLink}) or anything else that moves
 * bytes. Reads wait at most the given time; writes block until the bytes are handed to the driver.
 */
public interface SerialLink extends Closeable {
    /**
     * Reads up to {@code len} bytes, waiting at most {@code timeoutMs} for the first one.
     *
     * @return the number of bytes read, 0 on timeout
     * @throws IOException when the port is gone (unplugged, closed)
     */
    int read(byte[] buf, int off, int len, int timeoutMs) throws IOException;

    /** Writes all {@code len} bytes. */
    void write(byte[] buf, int off, int len) throws IOException;

    /** The port's name for messages, e.g. {@code /dev/ttyUSB0}. */
    String name();

    @Override
    void close() throws IOException;
}
