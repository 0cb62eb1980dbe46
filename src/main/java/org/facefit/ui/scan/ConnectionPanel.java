package org.facefit.ui.scan;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.io.IOException;
import java.util.List;
import java.util.prefs.Preferences;
import javax.swing.DefaultComboBoxModel;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.SwingWorker;
import org.facefit.scanner.JSerialCommLink;
import org.facefit.scanner.Messages;
import org.facefit.scanner.ScannerClient;
import org.facefit.scanner.SerialLink;
import org.facefit.scanner.SerialSettings;

/**
 * Port, baud rate and framing of the scanner, with Identify. The port list comes from jSerialComm;
 * the field is editable because pseudo-terminals (socat links such as {@code /tmp/host}) are not
 * listed. The choice is remembered (preferences node {@code org/facefit/ui/scan}).
 */
final class ConnectionPanel extends JPanel {
    static final String[] BAUDS = {"9600", "19200", "38400", "57600", "115200", "230400", "460800", "921600"};
    static final String[] FRAMINGS = {"8N1", "8E1", "8O1", "8N2", "7E1", "7O1"};

    private final JComboBox<String> port = new JComboBox<>();
    private final JComboBox<String> baud = new JComboBox<>(BAUDS);
    private final JComboBox<String> framing = new JComboBox<>(FRAMINGS);
    private final JButton identify = new JButton("Identify");
    private final JLabel ident = new JLabel("not identified");

    ConnectionPanel() {
        super(new BorderLayout(0, 2));
        JPanel row = new JPanel(new FlowLayout(FlowLayout.LEFT, 6, 2));
        add(row, BorderLayout.CENTER);
        JPanel identRow = new JPanel(new FlowLayout(FlowLayout.LEFT, 8, 0));
        identRow.add(ident);
        add(identRow, BorderLayout.SOUTH);
        port.setEditable(true);
        port.setName("scan.port");
        port.setPrototypeDisplayValue("/dev/ttyUSB0 — USB serial adapter xx");
        baud.setEditable(true);
        baud.setName("scan.baud");
        framing.setName("scan.framing");
        identify.setName("scan.identify");
        baud.setToolTipText("The serial line's speed in bits per second, as the scanner is set (type another value if needed)");
        framing.setToolTipText("Data bits, parity and stop bits of the serial line (8N1 for most scanners)");
        identify.setToolTipText("Ask the scanner on this port who it is (IDENT) without scanning");
        ident.setName("scan.ident");
        JButton refresh = new JButton("↻");
        refresh.setToolTipText("List the serial ports again");
        refresh.addActionListener(e -> refreshPorts());
        row.add(new JLabel("Port"));
        row.add(port);
        row.add(refresh);
        row.add(new JLabel("Baud"));
        row.add(baud);
        row.add(new JLabel("Framing"));
        row.add(framing);
        row.add(identify);
        identify.addActionListener(e -> identify());
        refreshPorts();
        Preferences p = prefs();
        String last = p.get("port", null);
        if (last != null) port.setSelectedItem(last);
        baud.setSelectedItem(p.get("baud", "115200"));
        framing.setSelectedItem(p.get("framing", "8N1"));
    }

    static Preferences prefs() {
        return Preferences.userRoot().node("org/facefit/ui/scan");
    }

    void refreshPorts() {
        Object current = port.getEditor().getItem();
        List<JSerialCommLink.PortInfo> ports = JSerialCommLink.listPorts();
        DefaultComboBoxModel<String> m = new DefaultComboBoxModel<>();
        for (JSerialCommLink.PortInfo p : ports) m.addElement(p.path());
        port.setModel(m);
        port.setToolTipText(ports.isEmpty() ? "No serial ports found; type a device (a socat pty such as /tmp/host)"
                : ports.stream().map(p -> p.path() + " — " + p.description()).reduce((a, b) -> a + "; " + b).orElse(""));
        if (current != null && !current.toString().isBlank()) port.setSelectedItem(current);
    }

    /** The port as typed or chosen, trimmed. */
    String portName() {
        Object o = port.isEditable() ? port.getEditor().getItem() : port.getSelectedItem();
        return o == null ? "" : o.toString().trim();
    }

    void setPortName(String name) {
        port.setSelectedItem(name);
        port.getEditor().setItem(name);
    }

    /** The settings; a bad baud rate or framing is an IllegalArgumentException with a one-line message. */
    SerialSettings settings() {
        String b = String.valueOf(baud.isEditable() ? baud.getEditor().getItem() : baud.getSelectedItem()).trim();
        int rate;
        try {
            rate = Integer.parseInt(b);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("baud rate \"" + b + "\" is not a whole number");
        }
        if (rate < 50 || rate > 4_000_000) throw new IllegalArgumentException("baud rate " + rate + " is out of range (50 … 4000000)");
        return SerialSettings.parseFraming(rate, String.valueOf(framing.getSelectedItem()));
    }

    /** Remembers the connection for the next time. */
    void remember() {
        Preferences p = prefs();
        p.put("port", portName());
        p.put("baud", String.valueOf(baud.getEditor().getItem()).trim());
        p.put("framing", String.valueOf(framing.getSelectedItem()));
    }

    /** Opens the port (one line on failure). */
    SerialLink open() throws IOException {
        String name = portName();
        if (name.isEmpty()) throw new IOException("no port chosen");
        return JSerialCommLink.open(name, settings());
    }

    void setBusy(boolean busy) {
        identify.setEnabled(!busy);
        port.setEnabled(!busy);
        baud.setEnabled(!busy);
        framing.setEnabled(!busy);
    }

    /** IDENTIFY off the event thread; the answer (or the problem) goes to the label. */
    void identify() {
        identify.setEnabled(false);
        ident.setText("asking…");
        new SwingWorker<String, Void>() {
            @Override
            protected String doInBackground() {
                try (SerialLink link = open()) {
                    Messages.Ident id = new ScannerClient(link, ScannerClient.Config.DEFAULT, null).identify();
                    return id.model() + ", firmware " + id.firmware() + ", up to " + id.maxSteps() + " × " + id.maxRows();
                } catch (Exception e) {
                    return "✗ " + (e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage());
                }
            }

            @Override
            protected void done() {
                identify.setEnabled(true);
                try {
                    ident.setText(get());
                    if (!get().startsWith("✗")) remember();
                } catch (Exception e) {
                    ident.setText("✗ " + e.getMessage());
                }
            }
        }.execute();
    }

    String identText() { return ident.getText(); }

    void showIdent(Messages.Ident id) {
        ident.setText(id.model() + ", firmware " + id.firmware() + ", up to " + id.maxSteps() + " × " + id.maxRows());
    }
}
