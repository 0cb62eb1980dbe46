package org.facefit.ui;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.Font;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import javax.swing.JOptionPane;
import javax.swing.JScrollPane;
import javax.swing.JTextArea;

/** Help → About FaceFit: version, libraries, and the bundled data with their provenance and licences. */
final class AboutDialog {
    /** Bundled data documents, shown in full. */
    static final String[] DATA_DOCS = {
            "/org/facefit/data/head/PROVENANCE.md",
            "/org/facefit/data/head/LICENSE_CC0.md",
            "/org/facefit/data/photo/PROVENANCE.md",
            "/org/facefit/data/photo/LICENSE_vladmandic_human_MIT.txt",
            "/org/facefit/data/anthropometry/PROVENANCE.md",
            "/org/facefit/data/makehuman-targets/PROVENANCE.md",
            "/org/facefit/data/models/README.md",
            "/org/facefit/data/models/LICENSE-mediapipe-Apache-2.0.txt",
    };
    static final String LIBRARIES = """
            Libraries:
              LWJGL 3.4.3 (BSD-3-Clause) and lwjgl3-awt 0.2.3 (MIT) — OpenGL in Swing
              JOML 1.10.8 (MIT) — vectors and matrices
              EJML 0.43.1 (Apache-2.0) — sparse linear algebra
              BoofCV 1.1.7 (Apache-2.0) — image processing
              FlatLaf 3.8 (Apache-2.0) — look and feel
              jSerialComm 2.11.4 (Apache-2.0 / LGPL-3.0) — serial ports
              Jackson 2.23.0 (Apache-2.0) — JSON
              ONNX Runtime 1.23.2 (MIT) — runs the face models
            """;

    private AboutDialog() {
    }

    static String text() {
        StringBuilder sb = new StringBuilder();
        String v = AboutDialog.class.getPackage().getImplementationVersion();
        sb.append("FaceFit ").append(v != null ? v : "0.1.0-SNAPSHOT").append('\n');
        sb.append("Turns a generic 3D head into a particular person's head by texture-mapping feedback.\n");
        sb.append("Java ").append(System.getProperty("java.version")).append(" (")
                .append(System.getProperty("java.vendor")).append(")\n\n");
        sb.append(LIBRARIES).append('\n');
        sb.append("Bundled data\n============\n\n");
        for (String doc : DATA_DOCS) {
            sb.append("--- ").append(doc.substring(doc.lastIndexOf("data/") + 5)).append(" ---\n");
            sb.append(read(doc)).append("\n\n");
        }
        return sb.toString();
    }

    private static String read(String resource) {
        try (InputStream in = AboutDialog.class.getResourceAsStream(resource)) {
            if (in == null) return "(missing from this build)";
            return new String(in.readAllBytes(), StandardCharsets.UTF_8).strip();
        } catch (IOException e) {
            return "(could not be read: " + e.getMessage() + ")";
        }
    }

    static void show(Component parent) {
        JTextArea area = new JTextArea(text());
        area.setEditable(false);
        area.setLineWrap(true);
        area.setWrapStyleWord(true);
        area.setFont(new Font(Font.MONOSPACED, Font.PLAIN, area.getFont().getSize()));
        area.setCaretPosition(0);
        JScrollPane sp = new JScrollPane(area);
        sp.setPreferredSize(new Dimension(680, 460));
        JOptionPane pane = new JOptionPane(sp, JOptionPane.PLAIN_MESSAGE);
        javax.swing.JDialog d = pane.createDialog(parent, "About FaceFit");
        ToolTips.forOptionButtons(pane, "Close this window (Esc)");
        d.setVisible(true);
        d.dispose();
    }
}
