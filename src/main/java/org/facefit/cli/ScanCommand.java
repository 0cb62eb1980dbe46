package org.facefit.cli;

import org.facefit.scanner.CylindricalScan;
import org.facefit.scanner.JSerialCommLink;
import org.facefit.scanner.Messages;
import org.facefit.scanner.ScanAssembler;
import org.facefit.scanner.ScanListener;
import org.facefit.scanner.ScanStore;
import org.facefit.scanner.ScannerText;
import org.facefit.scanner.ScannerClient;
import org.facefit.scanner.ScannerException;
import org.facefit.scanner.SerialLink;
import org.facefit.scanner.SerialSettings;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;

/** {@code ./facefit scan}: acquire a 360° scan from a scanner on a serial port into a folder (docs/scanner.md). */
public final class ScanCommand implements Command {
    @Override
    public String name() {
        return "scan";
    }

    @Override
    public String summary() {
        return "acquire a 360-degree head scan over a serial port (resumable)";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit scan --port DEVICE --out DIR [options]
                       ./facefit scan --list-ports
                Scans with a rotating-arm head scanner (docs/scanner-protocol.md). Each step is written to DIR as it
                arrives; when the scan is complete DIR also gets texture.png, face.png, range.pfm, points.ply, scan.json.
                  --port DEVICE     serial device (/dev/ttyUSB0, COM3, a socat pty link)
                  --out DIR         scan folder
                  --steps N         steps per 360-degree turn (default 360)
                  --rows R          samples per column (default 256)
                  --resume          complete the partial scan in DIR (asks the scanner for the missing steps only)
                  --discard         delete the scan in DIR first and start again
                  --baud B          baud rate (default 115200)
                  --framing F       data bits, parity, stop bits (default 8N1)
                  --timeout MS      reply timeout (default 1000; silence during a turn may last 3x this)
                  --retries K       tries per command and per missing step (default 3)
                  --step-deadline MS  the longest wait for the next complete step, whatever the scanner sends
                                    meanwhile (default 10x the silence, 30000)
                  --scan-deadline MS  the longest the whole scan or resume may take (default 600000)
                  --list-ports      list this machine's serial ports and exit
                Ctrl-C cancels: the steps already received stay in DIR for --resume.
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("port").option("out").option("steps").option("rows").option("baud")
                .option("framing").option("timeout").option("retries").option("step-deadline").option("scan-deadline")
                .flag("resume").flag("discard").flag("list-ports").parse(argList);
        if (a.has("list-ports")) {
            List<JSerialCommLink.PortInfo> ports = JSerialCommLink.listPorts();
            if (ports.isEmpty()) out.println("no serial ports found (ptys from socat are not listed; name them with --port)");
            for (JSerialCommLink.PortInfo p : ports) out.println(p.path() + "\t" + p.description());
            return 0;
        }
        String port = a.require("port");
        Path dir = Path.of(a.require("out"));
        if (a.has("resume") && a.has("discard")) throw new CliException("--resume and --discard exclude each other");
        SerialSettings settings;
        try {
            settings = SerialSettings.parseFraming(a.intValue("baud", 115200, 50, 4_000_000), a.get("framing", "8N1"));
        } catch (IllegalArgumentException e) {
            throw new CliException("--framing: " + e.getMessage());
        }
        int timeout = a.intValue("timeout", 1000, 10, 600_000);
        int silence = 3 * timeout;
        ScannerClient.Config config = new ScannerClient.Config(timeout, Math.max(15_000, 5 * timeout), silence,
                a.intValue("retries", 3, 0, 100),
                a.intValue("step-deadline", ScannerClient.Config.STEP_DEADLINE_SILENCES * silence, 10, Integer.MAX_VALUE),
                a.intValue("scan-deadline", ScannerClient.Config.DEFAULT_SCAN_DEADLINE_MS, 10, Integer.MAX_VALUE));
        try {
            if (a.has("discard") && (ScanStore.exists(dir) || !ScanAssembler.outputsIn(dir).isEmpty())) {
                ScanStore.discard(dir);
                err.println("scan: discarded the scan in " + dir);
            }
            if (!a.has("resume") && !ScanStore.exists(dir) && !ScanAssembler.outputsIn(dir).isEmpty()) {
                throw new CliException(dir + " holds the files of another scan (" + String.join(", ", ScanAssembler.outputsIn(dir))
                        + ") but no raw scan; use --discard to replace them or choose another folder");
            }
            if (!a.has("resume") && ScanStore.exists(dir)) {
                ScanStore old = ScanStore.open(dir);
                throw new CliException(dir + " already holds a scan (" + old.completeCount() + " of " + old.steps()
                        + " steps); use --resume to complete it or --discard to start again");
            }
            if (a.has("resume") && !ScanStore.exists(dir)) throw new CliException("--resume: no scan in " + dir);
        } catch (IOException e) {
            throw new CliException(e.getMessage(), 1);
        }
        int steps = a.intValue("steps", 360, 1, 65535), rows = a.intValue("rows", 256, 1, 65535);
        try (SerialLink link = JSerialCommLink.open(port, settings)) {
            ScannerClient client = new ScannerClient(link, config, new ScanListener() {
                int lastTenth = -1;

                @Override
                public void progress(int done, int total) {
                    int tenth = done * 10 / total;
                    if (tenth != lastTenth) {
                        lastTenth = tenth;
                        err.println("scan: " + done + " / " + total + " steps on disk");
                    }
                }

                @Override
                public void warning(String message) {
                    err.println("scan: warning: " + message);
                }
            });
            Thread main = Thread.currentThread();
            Thread hook = new Thread(() -> {
                client.cancel();
                try {
                    main.join(3000);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            });
            Runtime.getRuntime().addShutdownHook(hook);
            Messages.Ident id = client.identify();
            err.println("scan: " + ScannerText.sanitize(id.model()) + " firmware " + ScannerText.sanitize(id.firmware()) + " on " + port);
            ScanStore store;
            if (a.has("resume")) {
                store = ScanStore.open(dir);
                err.println("scan: resuming " + dir + ": " + store.missingSteps().length + " of " + store.steps() + " steps missing");
            } else {
                if (steps > id.maxSteps() || rows > id.maxRows()) {
                    throw new CliException("the scanner offers at most " + id.maxSteps() + " steps x " + id.maxRows() + " rows");
                }
                store = ScanStore.create(dir, steps, rows, id);
            }
            client.home();
            ScannerClient.Result r = a.has("resume") ? client.resume(store) : client.scan(store);
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException e) {
                // already shutting down
            }
            if (r.state() == ScannerClient.State.CANCELLED) {
                err.println("scan: cancelled; " + r.complete() + " of " + r.steps() + " steps kept in " + dir + " (--resume to complete)");
                return 130;
            }
            CylindricalScan scan = ScanAssembler.assemble(store);
            ScanAssembler.writeAll(scan, dir);
            out.println("scan: complete, " + r.steps() + " steps x " + store.rows() + " rows in " + dir + " (" + r.resent()
                    + " step(s) resent, " + r.badFrames() + " bad frame(s), " + r.garbageBytes() + " garbage byte(s))");
            return 0;
        } catch (ScannerException e) {
            throw new CliException(e.getMessage(), 1);
        } catch (IOException e) {
            throw new CliException(e.getMessage(), 1);
        }
    }
}
