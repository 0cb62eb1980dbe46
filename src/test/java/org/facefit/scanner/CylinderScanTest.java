package org.facefit.scanner;

import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;

class CylinderScanTest {
    static final double R = 80;
    static final int SEGMENTS = 720;
    /** A chord of a 720-gon sags R(1 − cos(π/720)) ≈ 0.00076 mm below the circle. */
    static final double TOL_SAG_MM = R * (1 - Math.cos(Math.PI / SEGMENTS)) + 1e-9;

    /** A closed-sided cylinder of radius R, height ±50, UV u = angle, v = height; textured by u. */
    static double[][] cylinder() {
        double[] p = new double[3 * SEGMENTS * 2];
        double[] uv = new double[2 * SEGMENTS * 2];
        int[] tri = new int[3 * SEGMENTS * 2];
        for (int i = 0; i < SEGMENTS; i++) {
            double a = 2 * Math.PI * i / SEGMENTS;
            for (int k = 0; k < 2; k++) {
                int v = 2 * i + k;
                p[3 * v] = R * Math.sin(a);
                p[3 * v + 1] = k == 0 ? -50 : 50;
                p[3 * v + 2] = R * Math.cos(a);
                uv[2 * v] = (double) i / SEGMENTS;
                uv[2 * v + 1] = k;
            }
            int a0 = 2 * i, a1 = 2 * i + 1, b0 = 2 * ((i + 1) % SEGMENTS), b1 = b0 + 1;
            tri[6 * i] = a0; tri[6 * i + 1] = b0; tri[6 * i + 2] = a1;
            tri[6 * i + 3] = a1; tri[6 * i + 4] = b0; tri[6 * i + 5] = b1;
        }
        double[] triD = new double[tri.length];
        for (int i = 0; i < tri.length; i++) triD[i] = tri[i];
        return new double[][] {p, uv, triD};
    }

    static int[] ints(double[] d) {
        int[] o = new int[d.length];
        for (int i = 0; i < d.length; i++) o[i] = (int) d[i];
        return o;
    }

    @Test
    void cylinderHasConstantRadiusAndTextureFollowsAngle() {
        double[][] c = cylinder();
        int[] tri = ints(c[2]);
        InterleavedU8 tex = Rgba.create(256, 4);
        for (int x = 0; x < 256; x++) for (int y = 0; y < 4; y++) Rgba.setRgb(tex, x, y, x, 0, 255 - x);
        CylindricalScan s = CylinderRasterizer.render(c[0], tri, c[1], tri, tex, 60, 20, -40, 40);
        assertEquals(60 * 20, s.validCount(), "every sample within the cylinder's height sees it");
        for (int r = 0; r < 20; r++) {
            for (int st = 0; st < 60; st++) {
                assertEquals(R, s.radius(st, r), TOL_SAG_MM, "radius at step " + st);
            }
        }
        // Step 15 is θ = 90°, u = 0.25 → red ≈ 0.25·256.
        int red = (s.color(15, 10) >> 16) & 0xFF;
        assertEquals(0.25 * 256 - 0.5, red, 1.0);
    }

    @Test
    void largestRadiusWins() {
        double[][] outer = cylinder();
        double[] inner = outer[0].clone();
        for (int i = 0; i < inner.length; i += 3) {
            inner[i] *= 0.5;
            inner[i + 2] *= 0.5;
        }
        int[] t = ints(outer[2]);
        int n = outer[0].length / 3;
        double[] both = new double[outer[0].length * 2];
        System.arraycopy(inner, 0, both, 0, inner.length);
        System.arraycopy(outer[0], 0, both, inner.length, inner.length);
        int[] tri = new int[t.length * 2];
        for (int i = 0; i < t.length; i++) {
            tri[i] = t[i];
            tri[t.length + i] = t[i] + n;
        }
        CylindricalScan s = CylinderRasterizer.render(both, tri, null, null, null, 36, 8, -40, 40);
        for (int st = 0; st < 36; st++) assertEquals(R, s.radius(st, 4), TOL_SAG_MM);
    }

    @Test
    void assemblyFilesRoundTrip(@TempDir Path tmp) throws Exception {
        double[][] c = cylinder();
        int[] tri = ints(c[2]);
        CylindricalScan s = CylinderRasterizer.render(c[0], tri, null, null, null, 48, 16, -60, 60);
        ScanAssembler.writeAll(s, tmp);
        for (String f : new String[] {"texture.png", "face.png", "range.pfm", "points.ply", "scan.json"}) {
            assertTrue(Files.size(tmp.resolve(f)) > 0, f);
        }
        int[] size = new int[2];
        float[] range = ScanAssembler.readPfm(tmp.resolve("range.pfm"), size);
        assertEquals(48, size[0]);
        assertEquals(16, size[1]);
        // Rows 0 and 15 lie above/below the cylinder (y = ±56 mm > 50): no data.
        assertTrue(Float.isNaN(range[0]));
        assertEquals(R, range[5 * 48 + 7], TOL_SAG_MM);
        double[] pts = PointCloudFiles.read(tmp.resolve("points.ply"));
        assertEquals(3 * s.validCount(), pts.length);
        for (int i = 0; i < pts.length; i += 3) assertEquals(R, Math.hypot(pts[i], pts[i + 2]), TOL_SAG_MM + 1e-4);
        int[] face = ScanAssembler.faceRect(s, ScanAssembler.FACE_HALF_ANGLE_DEG);
        assertEquals(24 - 10, face[0], "face crop starts 75° left of the centre column");
    }

    @Test
    void storeRefusesOverwriteAndReportsMissingSteps(@TempDir Path tmp) throws Exception {
        Messages.Ident id = new Messages.Ident("M", "F", 100, 100, 7, -10, 10, 0);
        ScanStore st = ScanStore.create(tmp.resolve("s"), 4, 3, id);
        st.putRange(new Messages.RangeProfile(1, 3, new boolean[] {true, true, false}, new int[] {5, 6, 0}));
        st.putTexture(new Messages.TextureStrip(1, 3, new int[] {1, 2, 3}));
        st.putRange(new Messages.RangeProfile(2, 3, new boolean[] {true, true, true}, new int[] {5, 6, 7}));
        ScanStore again = ScanStore.open(tmp.resolve("s"));
        assertArrayEquals(new int[] {0, 2, 3}, again.missingSteps());
        assertEquals(ScanStore.Status.PARTIAL, again.status());
        java.io.IOException e = assertThrows(java.io.IOException.class, () -> ScanStore.create(tmp.resolve("s"), 4, 3, id));
        assertTrue(e.getMessage().contains("already holds a scan"));
        assertThrows(java.io.IOException.class, () -> again.markStatus(ScanStore.Status.COMPLETE));
        again.discard();
        assertFalse(Files.exists(tmp.resolve("s")));
    }

    @Test
    void badPlyNamesFileAndLine(@TempDir Path tmp) throws Exception {
        Path f = tmp.resolve("bad.ply");
        Files.writeString(f, "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n4 five 6\n");
        java.io.IOException e = assertThrows(java.io.IOException.class, () -> PointCloudFiles.read(f));
        assertTrue(e.getMessage().contains("bad.ply: line 9"), e.getMessage());
    }
}
