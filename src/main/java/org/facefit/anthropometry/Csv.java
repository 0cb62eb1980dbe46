package org.facefit.anthropometry;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A small reader of RFC 4180 comma-separated tables (quoted fields, doubled quotes, a header row),
 * enough for the anthropometry tables. Rows come back as header → value maps, in file order.
 */
final class Csv {
    private Csv() {
    }

    /** Reads every row; {@code name} is used in error messages. */
    static List<Map<String, String>> read(InputStream in, String name) throws IOException {
        BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
        List<String> header = null;
        List<Map<String, String>> rows = new ArrayList<>();
        String line;
        int lineNo = 0;
        while ((line = r.readLine()) != null) {
            lineNo++;
            if (line.isBlank()) continue;
            List<String> fields = split(line, name, lineNo);
            if (header == null) {
                header = fields;
                continue;
            }
            if (fields.size() != header.size()) {
                throw new IOException(name + ": line " + lineNo + " has " + fields.size() + " fields, the header has " + header.size());
            }
            Map<String, String> row = new LinkedHashMap<>();
            for (int i = 0; i < fields.size(); i++) row.put(header.get(i), fields.get(i));
            rows.add(row);
        }
        if (header == null) throw new IOException(name + ": empty table");
        return rows;
    }

    private static List<String> split(String line, String name, int lineNo) throws IOException {
        List<String> out = new ArrayList<>();
        StringBuilder cur = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < line.length(); i++) {
            char c = line.charAt(i);
            if (quoted) {
                if (c == '"' && i + 1 < line.length() && line.charAt(i + 1) == '"') {
                    cur.append('"');
                    i++;
                } else if (c == '"') {
                    quoted = false;
                } else {
                    cur.append(c);
                }
            } else if (c == '"') {
                quoted = true;
            } else if (c == ',') {
                out.add(cur.toString());
                cur.setLength(0);
            } else {
                cur.append(c);
            }
        }
        if (quoted) throw new IOException(name + ": line " + lineNo + " has an unterminated quote");
        out.add(cur.toString());
        return out;
    }
}
