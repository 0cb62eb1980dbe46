package org.facefit.scanner;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.UUID;

/** A real pty pair made by socat (two linked pseudo-terminals), for the @Tag("serial") tests. */
final class PtyPair implements AutoCloseable {
    private static final long WAIT_MS = 5000;
    final Path a;
    final Path b;
    private final Process socat;

    PtyPair() throws IOException, InterruptedException {
        String id = UUID.randomUUID().toString().substring(0, 8);
        a = Path.of("/tmp/facefit-ptyA-" + id);
        b = Path.of("/tmp/facefit-ptyB-" + id);
        socat = new ProcessBuilder("socat", "-d", "-d",
                "pty,raw,echo=0,link=" + a, "pty,raw,echo=0,link=" + b)
                .redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        long end = System.currentTimeMillis() + WAIT_MS;
        while (!(Files.exists(a) && Files.exists(b))) {
            if (!socat.isAlive()) throw new IOException("socat exited with " + socat.exitValue());
            if (System.currentTimeMillis() > end) {
                close();
                throw new IOException("socat did not create " + a + " and " + b + " within " + WAIT_MS + " ms");
            }
            Thread.sleep(10);
        }
    }

    @Override
    public void close() {
        socat.destroy();
        try {
            socat.waitFor();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
