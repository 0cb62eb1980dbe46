package org.facefit.scanner;

/** A frame whose payload does not match its type (docs/scanner-protocol.md §3), or an unexpected frame. */
public class ProtocolException extends Exception {
    public ProtocolException(String message) {
        super(message);
    }
}
