package org.facefit.ui;

import java.awt.Component;
import javax.swing.JLabel;
import javax.swing.JOptionPane;

/** Help → Keyboard and mouse controls. */
final class ControlsDialog {
    static final String[][] CONTROLS = {
            {"Left-drag", "orbit around the head"},
            {"Right- or middle-drag (or Shift+left-drag)", "pan"},
            {"Mouse wheel", "zoom"},
            {"Double-click", "reset the camera"},
            {"1 / 2 / 3", "front / side / three-quarter view"},
            {"F", "fit the head to the view"},
            {"R", "reset the camera"},
            {"S / T / W", "shaded / textured / wireframe"},
            {"E", "wireframe overlay on or off"},
            {"Ctrl+O / Ctrl+Shift+O", "open a mesh / a texture"},
            {"Ctrl+N / Ctrl+Alt+O", "new project / open a project"},
            {"Ctrl+S / Ctrl+Shift+S", "save / save the project as"},
            {"Ctrl+Z / Ctrl+Shift+Z or Ctrl+Y", "undo / redo"},
            {"Ctrl+E", "export a textured OBJ or a screenshot"},
            {"Ctrl+Q", "quit"},
            {"F1", "this page"},
            {"Drop files on the window", "open meshes (.obj, .ply, .stl, .gltf, .glb) and textures (.png, .jpg, .bmp)"},
    };

    private ControlsDialog() {
    }

    static String html() {
        StringBuilder sb = new StringBuilder("<html><table cellpadding=3>");
        for (String[] row : CONTROLS) sb.append("<tr><td><b>").append(row[0]).append("</b></td><td>").append(row[1]).append("</td></tr>");
        return sb.append("</table></html>").toString();
    }

    static void show(Component parent) {
        JOptionPane.showMessageDialog(parent, new JLabel(html()), "Keyboard and mouse controls", JOptionPane.PLAIN_MESSAGE);
    }
}
