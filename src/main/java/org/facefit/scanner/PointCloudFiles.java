package org.facefit.scanner;

import org.facefit.files.AtomicFiles;
import org.facefit.files.InputFiles;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Point clouds on disk: PLY (written binary little-endian with colours; read ascii or binary, the
 * {@code vertex} element's x, y, z) and the {@code v} lines of an OBJ file — what scanners that
 * export files give. Bad files fail with one line naming file, line or byte, and the problem.
 */
public final class PointCloudFiles {
    private PointCloudFiles() {
    }

    /** Writes #P points (flat xyz) with optional 0xRRGGBB colours as binary little-endian PLY. */
    public static void writePly(double[] xyz, int[] rgb, Path file) throws IOException {
        int n = xyz.length / 3;
        StringBuilder h = new StringBuilder("ply\nformat binary_little_endian 1.0\ncomment FaceFit scan point cloud, mm\n");
        h.append("element vertex ").append(n).append("\nproperty float x\nproperty float y\nproperty float z\n");
        if (rgb != null) h.append("property uchar red\nproperty uchar green\nproperty uchar blue\n");
        h.append("end_header\n");
        AtomicFiles.write(file, out -> {
            out.write(h.toString().getBytes(StandardCharsets.US_ASCII));
            ByteBuffer b = ByteBuffer.allocate(15).order(ByteOrder.LITTLE_ENDIAN);
            for (int i = 0; i < n; i++) {
                b.clear();
                b.putFloat((float) xyz[3 * i]).putFloat((float) xyz[3 * i + 1]).putFloat((float) xyz[3 * i + 2]);
                if (rgb != null) b.put((byte) (rgb[i] >> 16)).put((byte) (rgb[i] >> 8)).put((byte) rgb[i]);
                out.write(b.array(), 0, b.position());
            }
        });
    }

    /** Reads points from a .ply or .obj file (by extension). */
    public static double[] read(Path file) throws IOException {
        String name = file.getFileName().toString().toLowerCase();
        if (name.endsWith(".ply")) return readPly(file);
        if (name.endsWith(".obj")) return readObj(file);
        throw new IOException(file + ": unknown point cloud type (want .ply or .obj)");
    }

    /** The {@code v x y z} lines of an OBJ file (faces and everything else are ignored). */
    public static double[] readObj(Path file) throws IOException {
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        double[] out = new double[16];
        int n = 0;
        for (int i = 0; i < lines.size(); i++) {
            String l = lines.get(i).trim();
            if (!l.startsWith("v ") && !l.startsWith("v\t")) continue;
            String[] t = l.split("\\s+");
            if (t.length < 4) throw new IOException(file + ": line " + (i + 1) + ": vertex needs x y z");
            if (3 * n + 3 > out.length) out = Arrays.copyOf(out, out.length * 2);
            for (int a = 0; a < 3; a++) {
                try {
                    out[3 * n + a] = Double.parseDouble(t[1 + a]);
                } catch (NumberFormatException e) {
                    throw new IOException(file + ": line " + (i + 1) + ": '" + t[1 + a] + "' is not a number");
                }
            }
            n++;
        }
        if (n == 0) throw new IOException(file + ": no vertices ('v' lines)");
        return Arrays.copyOf(out, 3 * n);
    }

    private record Prop(String name, String type) {
    }

    /** The x, y, z of the {@code vertex} element of an ascii or binary PLY file. */
    public static double[] readPly(Path file) throws IOException {
        byte[] all = InputFiles.readAllBytes(file);
        int pos = 0, line = 0;
        String format = null;
        List<Prop> props = new ArrayList<>();
        long count = -1;
        boolean inVertex = false, before = true;
        int propsBefore = 0; // bytes of elements before vertex are not supported in binary
        while (true) {
            int e = pos;
            while (e < all.length && all[e] != '\n') e++;
            if (e >= all.length) throw new IOException(file + ": line " + (line + 1) + ": PLY header has no end_header");
            String l = new String(all, pos, e - pos, StandardCharsets.US_ASCII).trim();
            line++;
            pos = e + 1;
            if (line == 1) {
                if (!l.equals("ply")) throw new IOException(file + ": line 1: not a PLY file (no 'ply' magic)");
                continue;
            }
            String[] t = l.split("\\s+");
            if (t[0].equals("format")) format = t.length > 1 ? t[1] : "";
            else if (t[0].equals("element")) {
                if (t.length < 3) throw new IOException(file + ": line " + line + ": element needs a name and count");
                if (inVertex) before = false;
                inVertex = t[1].equals("vertex");
                if (inVertex) {
                    if (!before) throw new IOException(file + ": line " + line + ": second vertex element");
                    count = Long.parseLong(t[2]);
                } else if (count < 0) {
                    propsBefore++;
                }
            } else if (t[0].equals("property") && inVertex) {
                if (t.length < 3) throw new IOException(file + ": line " + line + ": property needs a type and a name");
                if (t[1].equals("list")) throw new IOException(file + ": line " + line + ": list properties on vertices are not supported");
                props.add(new Prop(t[2], t[1]));
            } else if (t[0].equals("end_header")) break;
        }
        if (count < 0) throw new IOException(file + ": PLY has no vertex element");
        if (count > Integer.MAX_VALUE / 3) throw new IOException(file + ": PLY vertex count " + count + " too large");
        int ix = -1, iy = -1, iz = -1;
        for (int i = 0; i < props.size(); i++) {
            switch (props.get(i).name()) {
                case "x" -> ix = i;
                case "y" -> iy = i;
                case "z" -> iz = i;
                default -> { }
            }
        }
        if (ix < 0 || iy < 0 || iz < 0) throw new IOException(file + ": PLY vertex element lacks x, y or z");
        int n = (int) count;
        double[] out = new double[3 * n];
        if ("ascii".equals(format)) {
            String body = new String(all, pos, all.length - pos, StandardCharsets.US_ASCII);
            String[] rows = body.split("\n");
            if (propsBefore > 0) throw new IOException(file + ": elements before 'vertex' are not supported");
            if (rows.length < n) throw new IOException(file + ": PLY promises " + n + " vertices, has " + rows.length + " lines");
            for (int i = 0; i < n; i++) {
                String[] t = rows[i].trim().split("\\s+");
                if (t.length < props.size()) throw new IOException(file + ": line " + (line + i + 1) + ": " + props.size()
                        + " values expected");
                try {
                    out[3 * i] = Double.parseDouble(t[ix]);
                    out[3 * i + 1] = Double.parseDouble(t[iy]);
                    out[3 * i + 2] = Double.parseDouble(t[iz]);
                } catch (NumberFormatException e) {
                    throw new IOException(file + ": line " + (line + i + 1) + ": not a number");
                }
            }
            return out;
        }
        ByteOrder order;
        if ("binary_little_endian".equals(format)) order = ByteOrder.LITTLE_ENDIAN;
        else if ("binary_big_endian".equals(format)) order = ByteOrder.BIG_ENDIAN;
        else throw new IOException(file + ": unknown PLY format '" + format + "'");
        if (propsBefore > 0) throw new IOException(file + ": elements before 'vertex' are not supported");
        int stride = 0;
        int[] offs = new int[props.size()];
        for (int i = 0; i < props.size(); i++) {
            offs[i] = stride;
            stride += size(props.get(i).type(), file);
        }
        if ((long) stride * n > all.length - pos) {
            throw new IOException(file + ": byte " + all.length + ": PLY promises " + n + " vertices of " + stride
                    + " bytes, file ends early");
        }
        ByteBuffer b = ByteBuffer.wrap(all).order(order);
        int[] ids = {ix, iy, iz};
        for (int i = 0; i < n; i++) {
            for (int a = 0; a < 3; a++) {
                int at = pos + i * stride + offs[ids[a]];
                out[3 * i + a] = switch (props.get(ids[a]).type()) {
                    case "float", "float32" -> b.getFloat(at);
                    case "double", "float64" -> b.getDouble(at);
                    case "int", "int32" -> b.getInt(at);
                    case "short", "int16" -> b.getShort(at);
                    default -> throw new IOException(file + ": PLY coordinate type '" + props.get(ids[a]).type() + "' not supported");
                };
            }
        }
        return out;
    }

    private static int size(String type, Path file) throws IOException {
        return switch (type) {
            case "char", "uchar", "int8", "uint8" -> 1;
            case "short", "ushort", "int16", "uint16" -> 2;
            case "int", "uint", "float", "int32", "uint32", "float32" -> 4;
            case "double", "float64" -> 8;
            default -> throw new IOException(file + ": unknown PLY property type '" + type + "'");
        };
    }
}
