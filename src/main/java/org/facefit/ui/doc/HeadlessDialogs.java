package org.facefit.ui.doc;

import java.awt.Component;

/** {@link Dialogs} that show nothing and answer at once (see {@link Dialogs#headless()}): the tests'. */
final class HeadlessDialogs implements Dialogs {
    static final HeadlessDialogs INSTANCE = new HeadlessDialogs();

    private HeadlessDialogs() {
    }

    @Override
    public boolean error(Component owner, String title, String message) {
        return false;
    }

    @Override
    public int choose(Component owner, String title, Object message, Object[] options, int initial, int messageType) {
        return -1;
    }

    @Override
    public boolean confirm(Component owner, String title, String message) {
        return true;
    }
}
