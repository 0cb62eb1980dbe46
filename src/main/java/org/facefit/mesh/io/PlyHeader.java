package org.facefit.mesh.io;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import org.facefit.mesh.io.PlyReader.Element;
import org.facefit.mesh.io.PlyReader.Property;
import org.facefit.mesh.io.PlyReader.Type;

import static org.facefit.mesh.io.PlyReader.MAX_HEADER;

/**
 * A PLY header read from {@code ply} to {@code end_header}: the format, the elements with their
 * properties, and the line of {@code end_header}; unknown lines become warnings.
 */
final class PlyHeader {
    private final ByteSource in;
    private final String name;
    private final List<String> warnings;
    /** 0 ascii, 1 little endian, 2 big endian. */
    int format;
    /** The line being read; after {@link #read} the line of {@code end_header}. */
    long line = 1;
    final List<Element> elements = new ArrayList<>();

    private PlyHeader(ByteSource in, String name, List<String> warnings) {
        this.in = in;
        this.name = name;
        this.warnings = warnings;
    }

    /** Reads the header from the start of {@code in}; warnings are added to {@code warnings}. */
    static PlyHeader read(ByteSource in, String name, List<String> warnings) throws IOException {
        PlyHeader h = new PlyHeader(in, name, warnings);
        h.header();
        return h;
    }

    /** Rejects element counts that cannot fit in the rest of the file ({@code fileSize} -1: a stream, not checked). */
    void checkCountsFitFile(long fileSize) throws MeshFormatException {
        if (fileSize < 0) return;
        long available = fileSize - in.position();
        long needed = 0;
        for (Element e : elements) {
            long min = 0;
            for (Property p : e.properties) {
                min += format == 0 ? 2 : (p.isList() ? p.countType().size : p.type().size);
            }
            if (min > 0 && e.count > (available - needed) / min) {
                throw MeshFormatException.atLine(name, e.line, "element '" + e.name + "' declares " + e.count
                        + " items, more than the remaining " + available + " bytes of the file can hold");
            }
            needed += e.count * min;
        }
    }

    private MeshFormatException headerError(String problem) {
        return MeshFormatException.atLine(name, line, problem);
    }

    private String headerLine() throws IOException {
        StringBuilder sb = new StringBuilder();
        while (true) {
            if (in.position() > MAX_HEADER) throw headerError("header longer than " + MAX_HEADER + " bytes (no end_header)");
            int c = in.read();
            if (c < 0) {
                if (sb.length() == 0) throw headerError("file ends inside the header (no end_header)");
                return sb.toString();
            }
            if (c == '\n') return sb.toString();
            if (c == '\r') {
                if (in.peek() == '\n') in.read();
                return sb.toString();
            }
            if (c < 0x20 && c != '\t' || c == 0x7F) { // bytes >= 0x80: UTF-8 text in comments
                throw headerError(String.format("binary data (byte 0x%02X) in the header", c));
            }
            if (sb.length() > 4096) throw headerError("header line longer than 4096 characters");
            sb.append((char) c);
        }
    }

    private void header() throws IOException {
        String first = headerLine();
        if (!first.strip().equals("ply")) throw headerError("not a PLY file: the first line must be 'ply'");
        line++;
        boolean sawFormat = false;
        Element current = null;
        while (true) {
            String l = headerLine().strip();
            String[] t = l.split("\\s+");
            switch (t[0]) {
                case "format" -> {
                    if (t.length < 2) throw headerError("'format' without a format");
                    format = switch (t[1]) {
                        case "ascii" -> 0;
                        case "binary_little_endian" -> 1;
                        case "binary_big_endian" -> 2;
                        default -> throw headerError("unknown format '" + t[1] + "'");
                    };
                    if (t.length > 2 && !t[2].startsWith("1")) throw headerError("unsupported PLY version " + t[2]);
                    sawFormat = true;
                }
                case "comment", "obj_info", "" -> { }
                case "element" -> {
                    if (t.length != 3) throw headerError("'element' needs a name and a count");
                    long n;
                    try {
                        n = Long.parseLong(t[2]);
                    } catch (NumberFormatException e) {
                        throw headerError("element count '" + t[2] + "' is not an integer");
                    }
                    if (n < 0) throw headerError("negative element count " + n);
                    for (Element e : elements) if (e.name.equals(t[1])) throw headerError("element '" + t[1] + "' declared twice");
                    current = new Element(t[1], n, line);
                    elements.add(current);
                }
                case "property" -> {
                    if (current == null) throw headerError("'property' before any 'element'");
                    Property p;
                    if (t.length >= 2 && t[1].equals("list")) {
                        if (t.length != 5) throw headerError("'property list' needs a count type, an item type and a name");
                        Type ct = Type.parse(t[2]), it = Type.parse(t[3]);
                        if (ct == null) throw headerError("unknown type '" + t[2] + "'");
                        if (it == null) throw headerError("unknown type '" + t[3] + "'");
                        if (!ct.integer) throw headerError("list count type '" + t[2] + "' is not an integer type");
                        p = new Property(t[4], it, ct);
                    } else {
                        if (t.length != 3) throw headerError("'property' needs a type and a name");
                        Type ty = Type.parse(t[1]);
                        if (ty == null) throw headerError("unknown type '" + t[1] + "'");
                        p = new Property(t[2], ty, null);
                    }
                    for (Property q : current.properties) {
                        if (q.name().equals(p.name())) throw headerError("property '" + p.name() + "' declared twice in element '" + current.name + "'");
                    }
                    current.properties.add(p);
                }
                case "end_header" -> {
                    if (!sawFormat) throw headerError("no 'format' line before end_header");
                    return;
                }
                default -> warnings.add(name + ", line " + line + ": unknown header line '"
                        + l.substring(0, Math.min(l.length(), 60)) + "' skipped");
            }
            line++;
        }
    }
}
