package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.*;

import org.junit.jupiter.api.Test;

/** Help → About lists the bundled data with their provenance and licences, read from the jar. */
class AboutDialogTest {
    @Test
    void aboutTextCarriesEveryBundledDataDocument() {
        String text = AboutDialog.text();
        for (String doc : AboutDialog.DATA_DOCS) {
            assertNotNull(AboutDialog.class.getResource(doc), "missing resource " + doc);
            assertTrue(text.contains(doc.substring(doc.lastIndexOf("data/") + 5)), doc);
        }
        assertFalse(text.contains("(missing from this build)"), text);
        // The licences named in the PROVENANCE files are there in full.
        assertTrue(text.contains("CC0"), "head licence");
        assertTrue(text.contains("public domain"), "photo status");
        assertTrue(text.contains("MIT"), "MediaPipe annotation licence");
        assertTrue(text.startsWith("FaceFit "), text);
    }

    @Test
    void controlsHelpNamesEveryKey() {
        String html = ControlsDialog.html();
        for (String key : new String[] {"1 / 2 / 3", "F", "S / T / W", "Double-click", "Mouse wheel", "Craft mode",
                "Shift+left-drag on the face", "Step through a pull"}) {
            assertTrue(html.contains(key), key);
        }
    }
}
