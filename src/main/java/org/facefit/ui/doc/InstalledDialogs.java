package org.facefit.ui.doc;

/** Holds the {@link Dialogs} service in use (an interface cannot hold a changing field). */
final class InstalledDialogs {
    static volatile Dialogs current = Dialogs.swing();

    private InstalledDialogs() {
    }
}
