package org.facefit.scanner;

import com.fazecast.jSerialComm.SerialPort;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;

/** A {@link SerialLink} on a real serial port (or a pty) through jSerialComm. */
public final class JSerialCommLink implements SerialLink {
    /** A port the system knows: its path (to pass to {@link #open}) and a description. */
    public record PortInfo(String path, String description) {
    }

    private final SerialPort port;
    private final String name;

    private JSerialCommLink(SerialPort port, String name) {
        this.port = port;
        this.name = name;
    }

    /** The serial ports of this machine (USB adapters, built-in ports). Ptys are not listed: name them directly. */
    public static List<PortInfo> listPorts() {
        List<PortInfo> out = new ArrayList<>();
        for (SerialPort p : SerialPort.getCommPorts()) {
            out.add(new PortInfo(p.getSystemPortPath(), p.getPortDescription()));
        }
        return out;
    }

    /**
     * Opens {@code portName} (a path such as {@code /dev/ttyUSB0}, a pty link, or {@code COM3}).
     *
     * @throws IOException with a one-line message if the port cannot be opened
     */
    public static JSerialCommLink open(String portName, SerialSettings s) throws IOException {
        SerialPort p;
        try {
            p = SerialPort.getCommPort(portName);
        } catch (RuntimeException e) {
            throw new IOException("no serial port '" + portName + "' (no such device; ./facefit scan --list-ports lists them)");
        }
        p.setComPortParameters(s.baud(), s.dataBits(), switch (s.stopBits()) {
            case ONE -> SerialPort.ONE_STOP_BIT;
            case ONE_POINT_FIVE -> SerialPort.ONE_POINT_FIVE_STOP_BITS;
            case TWO -> SerialPort.TWO_STOP_BITS;
        }, switch (s.parity()) {
            case NONE -> SerialPort.NO_PARITY;
            case ODD -> SerialPort.ODD_PARITY;
            case EVEN -> SerialPort.EVEN_PARITY;
            case MARK -> SerialPort.MARK_PARITY;
            case SPACE -> SerialPort.SPACE_PARITY;
        });
        p.setFlowControl(SerialPort.FLOW_CONTROL_DISABLED);
        p.setComPortTimeouts(SerialPort.TIMEOUT_NONBLOCKING | SerialPort.TIMEOUT_WRITE_BLOCKING, 0, 0);
        if (!p.openPort()) {
            throw new IOException("cannot open serial port '" + portName + "' (missing, busy, or no permission; error "
                    + p.getLastErrorCode() + ")");
        }
        return new JSerialCommLink(p, portName);
    }

    /**
     * Polls {@code bytesAvailable()} every millisecond up to the timeout and then reads what is there
     * without blocking. (The driver's own read timeouts on Linux count in tenths of a second, too
     * coarse for a protocol whose frames arrive every few milliseconds.)
     */
    @Override
    public int read(byte[] buf, int off, int len, int timeoutMs) throws IOException {
        long end = System.nanoTime() + Math.max(0, timeoutMs) * 1_000_000L;
        while (true) {
            int avail = port.bytesAvailable();
            if (avail < 0) throw new IOException("serial port '" + name + "' failed while reading (disconnected?)");
            if (avail > 0) {
                int n = port.readBytes(buf, Math.min(avail, len), off);
                if (n < 0) throw new IOException("serial port '" + name + "' failed while reading (disconnected?)");
                return n;
            }
            if (System.nanoTime() >= end) return 0;
            try {
                Thread.sleep(1);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return 0;
            }
        }
    }

    @Override
    public void write(byte[] buf, int off, int len) throws IOException {
        int done = 0;
        while (done < len) {
            int n = port.writeBytes(buf, len - done, off + done);
            if (n < 0) throw new IOException("serial port '" + name + "' failed while writing (disconnected?)");
            done += n;
        }
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public void close() {
        port.closePort();
    }
}
