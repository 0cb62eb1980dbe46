package org.facefit.ui.scan;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.UUID;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.scanner.FaultPlan;
import org.facefit.scanner.JSerialCommLink;
import org.facefit.scanner.ScanSubject;
import org.facefit.scanner.ScannerSimulator;
import org.facefit.scanner.SerialLink;
import org.facefit.scanner.SerialSettings;

/** A socat pty pair with the scanner simulator on end {@link #scanner}; the host opens {@link #host}. */
final class Pty implements AutoCloseable {
    private static final long WAIT_MS = 5000;
    final Path scanner;
    final Path host;
    private final Process socat;
    private SerialLink simLink;
    private ScannerSimulator sim;
    private Thread simThread;

    Pty() throws IOException, InterruptedException {
        String id = UUID.randomUUID().toString().substring(0, 8);
        scanner = Path.of("/tmp/facefit-ui-scan-" + id);
        host = Path.of("/tmp/facefit-ui-host-" + id);
        socat = new ProcessBuilder("socat", "-d", "-d", "pty,raw,echo=0,link=" + scanner, "pty,raw,echo=0,link=" + host)
                .redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        long end = System.currentTimeMillis() + WAIT_MS;
        while (!(Files.exists(scanner) && Files.exists(host))) {
            if (!socat.isAlive()) throw new IOException("socat exited with " + socat.exitValue());
            if (System.currentTimeMillis() > end) {
                close();
                throw new IOException("socat made no ptys within " + WAIT_MS + " ms");
            }
            Thread.sleep(10);
        }
    }

    static ScanSubject subject() throws IOException {
        InterleavedU8 photo;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        }
        return new ScanSubject(EmbeddedData.genericHead(), photo, 100, new double[] {1.05, 0.97, 1.02});
    }

    /** Starts the simulator; {@code stepMs} slows the arm down. */
    Pty simulator(ScanSubject subject, int stepMs) throws IOException {
        simLink = JSerialCommLink.open(scanner.toString(), SerialSettings.DEFAULT);
        sim = new ScannerSimulator(simLink, subject, FaultPlan.NONE, stepMs);
        simThread = new Thread(sim, "scanner-sim");
        simThread.setDaemon(true);
        simThread.start();
        return this;
    }

    SerialLink openHost() throws IOException {
        return JSerialCommLink.open(host.toString(), SerialSettings.DEFAULT);
    }

    @Override
    public void close() {
        if (sim != null) {
            sim.stop();
            try {
                simThread.join(2000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            try {
                simLink.close();
            } catch (IOException e) {
                // closing a pty end cannot lose anything
            }
        }
        socat.destroy();
        try {
            socat.waitFor();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
