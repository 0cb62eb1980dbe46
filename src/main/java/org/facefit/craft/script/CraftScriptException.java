package org.facefit.craft.script;

/** A craft script that cannot be used; the message is one line naming the file, the line and column, and the problem. */
public final class CraftScriptException extends Exception {
    public CraftScriptException(String message) {
        super(message);
    }
}
