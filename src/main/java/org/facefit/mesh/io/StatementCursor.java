package org.facefit.mesh.io;

import java.nio.charset.StandardCharsets;

/** A token cursor over the statement bytes of an {@link ObjLexer}, for the MTL and ASCII STL readers. */
final class StatementCursor {
    final ObjLexer lex;
    int pos, ts, te;

    StatementCursor(ObjLexer lex) {
        this.lex = lex;
    }

    boolean token() {
        while (pos < lex.len && ObjLexer.isSpace(lex.buf[pos])) pos++;
        if (pos >= lex.len) return false;
        ts = pos;
        while (pos < lex.len && !ObjLexer.isSpace(lex.buf[pos])) pos++;
        te = pos;
        return true;
    }

    boolean is(String k) {
        if (te - ts != k.length()) return false;
        for (int i = 0; i < k.length(); i++) if (lex.buf[ts + i] != k.charAt(i)) return false;
        return true;
    }

    String text() {
        return new String(lex.buf, ts, te - ts, StandardCharsets.UTF_8);
    }

    String rest() {
        int s = pos, e = lex.len;
        while (s < e && ObjLexer.isSpace(lex.buf[s])) s++;
        while (e > s && ObjLexer.isSpace(lex.buf[e - 1])) e--;
        return new String(lex.buf, s, e - s, StandardCharsets.UTF_8);
    }

    double number(String file, String what) throws MeshFormatException {
        double d = AsciiNumbers.parseDouble(lex.buf, ts, te);
        if (!Double.isFinite(d)) {
            throw MeshFormatException.atLine(file, lex.line, what + " is not a finite number: '" + AsciiNumbers.show(lex.buf, ts, te) + "'");
        }
        return d;
    }
}
