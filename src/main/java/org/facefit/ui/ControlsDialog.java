package org.facefit.ui;

import java.awt.BorderLayout;
import java.awt.Desktop;
import java.awt.Dimension;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import javax.swing.JDialog;
import javax.swing.JEditorPane;
import javax.swing.JScrollPane;
import javax.swing.event.HyperlinkEvent;
import org.facefit.ui.doc.EscapeCloses;
import org.facefit.ui.doc.UserPrefs;

/**
 * Help → Keyboard and mouse controls (F1): every mode, gesture and shortcut of the main window, the
 * teaching windows' keys, and links to the documentation (opened in the desktop's browser when it
 * has one; the link's address is in the status bar otherwise). Escape closes it.
 */
final class ControlsDialog {
    /** A titled group of (keys or gesture, what it does). */
    record Section(String title, List<String[]> rows) {
    }

    /** The documents linked at the bottom: file under docs/, what it covers. */
    static final String[][] DOCS = {
            {"ui.md", "the main window, every control, system properties"},
            {"walkthrough.md", "the paper's mouth experiment step by step"},
            {"mapping.md", "how mapping works and what map writes"},
            {"templates.md", "the curve templates and their parameters w, h, L"},
            {"project-format.md", "the project file"},
            {"mesh-formats.md", "mesh formats in and out"},
            {"scanner.md", "connecting a scanner"},
            {"facespace.md", "the face space and its lesson"},
            {"craft.md", "crafting a face by pulling, Craft mode and its pull stepper"},
    };

    private ControlsDialog() {
    }

    static List<Section> sections() {
        String depth = cap(UserPrefs.depthModifier());
        return List.of(
                new Section("Camera (3D view)", List.of(
                        row("Left-drag (View mode; Template mode off a curve)", "orbit around the head"),
                        row("Right- or middle-drag, Shift+left-drag", "pan"),
                        row("Mouse wheel", "zoom about the point under the cursor"),
                        row("Double-click", "reset the camera"),
                        row("1 / 2 / 3", "front / left side / three-quarter view"),
                        row("4 / 5 / 6", "back / right side / top view"),
                        row("O", "orthographic or perspective projection"),
                        row("F / R", "fit the head to the view / reset the camera"),
                        row("S / T / W", "shaded / textured / wireframe"),
                        row("E", "wireframe overlay on or off"))),
                new Section("Modes (Mapping menu, buttons above the photo)", List.of(
                        row("View", "the mouse moves the camera only"),
                        row("Points", "click the head to add a feature point (on the active contour), then click the photo "
                                + "for its texture point; drag a point on the head or on the photo to move it"),
                        row("Points: right-click a point", "delete it (also Delete with the point selected)"),
                        row("Template", "drag a mouth or eye curve: up/down its width w; " + depth + "+drag its depth h; "
                                + "Shift+drag its half-length L; the mesh and the texture follow"),
                        row("Escape", "cancel the drag or the pending point"),
                        row("Photo: wheel / right-drag / right double-click", "zoom / pan / fit the photo"))),
                new Section("Craft mode (Craft menu, the tool bar's Craft button)", List.of(
                        row("Left-drag a handle (a dot on a curve)", "pull that point of the contour curve; a segment of the curve "
                                + "follows, the longer the pull the longer the segment"),
                        row("Shift+left-drag on the face", "pull any point of the face"),
                        row(depth + " held while pulling", "up/down moves the point towards/away from you"),
                        row("Other drags, wheel, double-click", "turn, pan, zoom and reset Craft mode's view, as above"),
                        row("1–6, O, F, R", "the camera keys above act on Craft mode's view while it shows"),
                        row("Ctrl+Z / Ctrl+Shift+Z", "undo / redo a whole pull (or a reset)"),
                        row("Craft → Step through a pull…", "the last pull stage by stage (the stepper keys below)"))),
                new Section("Files and editing", List.of(
                        row("Ctrl+O", "open a project, mesh or photo (chosen by the file's type)"),
                        row("Ctrl+Shift+O / File → Open mesh…", "open a photo / a mesh"),
                        row("Ctrl+N / Ctrl+Alt+O", "new project / open a project"),
                        row("Ctrl+S / Ctrl+Shift+S", "save / save the project as"),
                        row("Ctrl+Z / Ctrl+Shift+Z or Ctrl+Y", "undo / redo"),
                        row("Ctrl+E", "export the head: glTF (.glb with the texture), PLY, textured OBJ, or a screenshot"),
                        row("Ctrl+Q", "quit"),
                        row("Drop files on the window", "open meshes (.obj, .ply, .stl, .gltf, .glb), photos (.png, .jpg, .bmp), projects"),
                        row("Click the status bar's message", "every message of this session (View → Messages…)"))),
                new Section("Teach", List.of(
                        row("Ctrl+Shift+T / Ctrl+Shift+C / Ctrl+Shift+F", "teaching stepper / compare without and with templates "
                                + "/ face-space lesson"),
                        row("Stepper: → ↓ Page Down / ← ↑ Page Up", "next / previous stage"),
                        row("Stepper: Home / End", "first / last stage"),
                        row("Stepper: click the flattened region", "choose the vertex whose weights are shown"),
                        row("Compare: H / M / L / Z", "heat-map / next metric / log or linear scale / zoom on the mouth"),
                        row("Escape", "closes any tool window (stepper, compare, face-space lesson, pull stepper, messages, this page)"))),
                new Section("Help", List.<String[]>of(row("F1", "this page"))));
    }

    private static String[] row(String keys, String what) {
        return new String[] {keys, what};
    }

    private static String cap(String modifier) {
        StringBuilder sb = new StringBuilder();
        for (String p : modifier.split("\\+")) {
            if (sb.length() > 0) sb.append('+');
            sb.append(p.substring(0, 1).toUpperCase(Locale.ROOT)).append(p.substring(1));
        }
        return sb.toString();
    }

    /** The documentation folder next to the jar or the working folder, or null. */
    static Path docsFolder() {
        try {
            Path jar = Path.of(ControlsDialog.class.getProtectionDomain().getCodeSource().getLocation().toURI());
            for (Path p = jar; p != null; p = p.getParent()) {
                if (Files.isRegularFile(p.resolve("docs").resolve("ui.md"))) return p.resolve("docs");
            }
        } catch (Exception e) {
            // no code source: try the working folder
        }
        Path here = Path.of("docs").toAbsolutePath();
        return Files.isRegularFile(here.resolve("ui.md")) ? here : null;
    }

    static String html() {
        StringBuilder sb = new StringBuilder("<html><body style='font-family:sans-serif'>");
        for (Section s : sections()) {
            sb.append("<h3>").append(s.title()).append("</h3><table cellpadding=2>");
            for (String[] r : s.rows()) {
                sb.append("<tr><td valign=top><b>").append(r[0]).append("</b></td><td>").append(r[1]).append("</td></tr>");
            }
            sb.append("</table>");
        }
        Path docs = docsFolder();
        sb.append("<h3>Documentation</h3><ul>");
        for (String[] d : DOCS) {
            if (docs == null) sb.append("<li>docs/").append(d[0]);
            else sb.append("<li><a href='").append(docs.resolve(d[0]).toUri()).append("'>docs/").append(d[0]).append("</a>");
            sb.append(" — ").append(d[1]).append("</li>");
        }
        return sb.append("</ul></body></html>").toString();
    }

    static JDialog show(MainWindow parent) {
        JDialog d = new JDialog(parent, "Keyboard and mouse controls", java.awt.Dialog.ModalityType.MODELESS);
        d.setName("help.controls");
        JEditorPane text = new JEditorPane("text/html", html());
        text.setEditable(false);
        text.setCaretPosition(0);
        text.addHyperlinkListener(e -> {
            if (e.getEventType() == HyperlinkEvent.EventType.ACTIVATED) openLink(parent, e.getDescription());
        });
        JScrollPane scroll = new JScrollPane(text);
        scroll.setPreferredSize(new Dimension(760, 640));
        d.getContentPane().add(scroll, BorderLayout.CENTER);
        EscapeCloses.install(d);
        d.pack();
        d.setLocationRelativeTo(parent);
        d.setVisible(true);
        return d;
    }

    private static void openLink(MainWindow parent, String href) {
        try {
            if (Desktop.isDesktopSupported() && Desktop.getDesktop().isSupported(Desktop.Action.BROWSE)) {
                Desktop.getDesktop().browse(new URI(href));
                return;
            }
        } catch (Exception e) {
            // fall through: say where the document is
        }
        parent.status().message("Documentation: " + href);
    }
}
