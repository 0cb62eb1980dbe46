package org.facefit.cli;

import org.facefit.data.EmbeddedData;
import org.facefit.correspond.HeadLandmarks;
import org.facefit.fit.ScanLandmarks;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.scanner.FaultPlan;
import org.facefit.scanner.JSerialCommLink;
import org.facefit.mapping.DefaultMapping;
import org.facefit.scanner.ScanSubject;
import org.facefit.scanner.ScannerSimulator;
import org.facefit.scanner.SerialLink;
import org.facefit.scanner.SerialSettings;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** {@code ./facefit scanner-sim}: a simulated rotating-arm head scanner on a serial device (docs/scanner.md). */
public final class ScannerSimCommand implements Command {
    @Override
    public String name() {
        return "scanner-sim";
    }

    @Override
    public String summary() {
        return "simulate a rotating-arm head scanner on a serial port (for classrooms and tests)";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit scanner-sim --port DEVICE [options]
                Speaks the FaceFit scanner protocol (docs/scanner-protocol.md) on DEVICE, measuring a textured mesh.
                  --port DEVICE        serial device, e.g. /dev/ttyUSB1 or one end of a socat pty pair
                  --mesh M.obj         the head to scan (default: the embedded generic head, units dm)
                  --texture T.png      its texture (default: the embedded portrait, worn through the default project's mapping)
                  --unit-mm U          mm per mesh unit (default 100: decimetres)
                  --scale SX,SY,SZ     per-axis scale of the person relative to the mesh (default 1,1,1)
                  --steps N            the most steps per turn the scanner offers (default 3600)
                  --fault SPEC         injected faults, e.g. drop:0.01,crc:0.02,garbage:0.01,stall@12,stallms:2000,disconnect@40,seed:7
                  --step-ms MS         time the arm takes per step (default 0)
                  --baud B             baud rate (default 115200; framing 8N1)
                  --landmarks-out F    write the head landmarks' positions in the scanner frame (mm) as JSON
                  --once               exit once a turn is done and the host has been quiet for 3 s
                Runs until Ctrl-C, the port closes, or a planned disconnect.
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("port").option("mesh").option("texture").option("unit-mm").option("scale")
                .option("steps").option("fault").option("step-ms").option("baud").option("landmarks-out").flag("once").parse(argList);
        String port = a.require("port");
        FaultPlan faults;
        try {
            faults = FaultPlan.parse(a.get("fault", ""));
        } catch (IllegalArgumentException e) {
            throw new CliException("--fault: " + e.getMessage());
        }
        double[] scale = parseScale(a.get("scale", "1,1,1"));
        Mesh mesh;
        InterleavedU8 texture;
        try {
            Path m = a.path("mesh");
            mesh = m == null ? (a.path("texture") == null ? DefaultMapping.texturedHead() : EmbeddedData.genericHead()) : MeshIO.read(m);
            Path t = a.path("texture");
            if (t != null) {
                texture = ImageFiles.read(t);
            } else if (m == null) {
                try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
                    texture = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
                }
            } else {
                texture = null;
            }
        } catch (IOException e) {
            throw new CliException(e.getMessage(), 1);
        }
        ScanSubject subject = new ScanSubject(mesh, texture, a.doubleValue("unit-mm", 100), scale);
        Path lmOut = a.path("landmarks-out");
        if (lmOut != null) writeLandmarks(subject, lmOut, a.path("mesh") == null);
        int baud = a.intValue("baud", 115200, 50, 4_000_000);
        SerialLink link;
        try {
            link = JSerialCommLink.open(port, SerialSettings.DEFAULT.withBaud(baud));
        } catch (IOException e) {
            throw new CliException(e.getMessage(), 1);
        }
        ScannerSimulator sim = new ScannerSimulator(link, subject, faults, a.intValue("step-ms", 0, 0, 60_000),
                a.intValue("steps", ScannerSimulator.MAX_STEPS, 1, ScannerSimulator.MAX_STEPS), a.has("once"));
        Runtime.getRuntime().addShutdownHook(new Thread(sim::stop));
        err.println("scanner-sim: " + ScannerSimulator.MODEL + " serving on " + port + " at " + baud + " 8N1 (Ctrl-C to stop)");
        sim.run();
        try {
            link.close();
        } catch (IOException e) {
            // closing a port that is gone
        }
        if (sim.disconnected()) err.println("scanner-sim: disconnected as planned (" + a.get("fault", "") + ")");
        return 0;
    }

    static double[] parseScale(String s) throws CliException {
        String[] t = s.split(",");
        if (t.length != 3) throw new CliException("--scale needs three numbers SX,SY,SZ, got '" + s + "'");
        double[] v = new double[3];
        for (int i = 0; i < 3; i++) {
            try {
                v[i] = Double.parseDouble(t[i].trim());
            } catch (NumberFormatException e) {
                throw new CliException("--scale: '" + t[i] + "' is not a number");
            }
            if (!(v[i] > 0)) throw new CliException("--scale values must be positive, got '" + s + "'");
        }
        return v;
    }

    private void writeLandmarks(ScanSubject subject, Path file, boolean embedded) throws CliException {
        if (!embedded) throw new CliException("--landmarks-out knows the landmarks of the embedded head only");
        Map<String, double[]> lm = new LinkedHashMap<>();
        for (Map.Entry<String, Integer> e : HeadLandmarks.embedded().all().entrySet()) lm.put(e.getKey(), subject.vertexInScanner(e.getValue()));
        try {
            ScanLandmarks.write(file, lm);
        } catch (IOException e) {
            throw new CliException("cannot write " + file + ": " + e.getMessage(), 1);
        }
    }
}
