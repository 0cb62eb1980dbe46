package org.facefit.facespace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.List;
import java.util.Random;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class FaceSpaceIOTest {
    @TempDir
    Path dir;

    static FaceSpace small() {
        Random r = new Random(2);
        int nv = 20;
        List<double[]> faces = new ArrayList<>();
        for (int f = 0; f < 7; f++) faces.add(r.doubles(3 * nv).toArray());
        PcaSpace global = PcaBuilder.build(faces, IntStream.range(0, nv).toArray(), 0.98);
        EnumMap<FaceRegion, PcaSpace> regions = new EnumMap<>(FaceRegion.class);
        for (FaceRegion reg : FaceRegion.values()) regions.put(reg, PcaBuilder.build(faces, new int[] {reg.ordinal(), reg.ordinal()
                + 10}, 0.98));
        return new FaceSpace(nv, 0.98, global, regions);
    }

    @Test
    void roundTripIsExact() throws IOException {
        FaceSpace s = small();
        Path f = dir.resolve("s.fs");
        FaceSpaceIO.write(s, f);
        FaceSpace t = FaceSpaceIO.read(f);
        assertEquals(s.vertexCount(), t.vertexCount());
        assertEquals(s.keepFraction(), t.keepFraction());
        assertSame(s.global(), t.global());
        for (FaceRegion r : FaceRegion.values()) assertSame(s.region(r), t.region(r));
        assertArrayEquals(FaceSpaceIO.encode(s), Files.readAllBytes(f));
    }

    private static void assertSame(PcaSpace a, PcaSpace b) {
        assertArrayEquals(a.vertices(), b.vertices());
        assertEquals(a.modeCount(), b.modeCount());
        assertEquals(a.totalVariance(), b.totalVariance());
        assertEquals(a.sampleCount(), b.sampleCount());
        for (int i = 0; i < a.modeCount(); i++) {
            assertEquals(a.variance(i), b.variance(i));
            for (int j = 0; j < 3 * a.vertexCount(); j++) assertEquals(a.mode(i, j), b.mode(i, j));
        }
        for (int j = 0; j < 3 * a.vertexCount(); j++) assertEquals(a.mean(j), b.mean(j));
    }

    @Test
    void errorsNameTheFileAndOffset() throws IOException {
        byte[] good = FaceSpaceIO.encode(small());
        Path f = dir.resolve("bad.fs");
        // header 28 bytes, then "GLOBAL" (4 + 6), three counts (12) and the total variance (8): the arrays start at 58
        Files.write(f, Arrays.copyOf(good, 100));
        FaceSpaceFormatException e = assertThrows(FaceSpaceFormatException.class, () -> FaceSpaceIO.read(f));
        assertEquals(f + ": at byte 58: file ends while reading the arrays of GLOBAL (" + (4 * 20 + 8 * (60 + 6 + 6 * 60))
                + " bytes needed, 42 left)",
                e.getMessage());
        byte[] magic = good.clone();
        magic[0] = 'X';
        Files.write(f, magic);
        assertEquals(f + ": at byte 0: not a FaceFit face-space file (bad magic number)",
                assertThrows(FaceSpaceFormatException.class, () -> FaceSpaceIO.read(f)).getMessage());
        byte[] version = good.clone();
        ByteBuffer.wrap(version).order(ByteOrder.LITTLE_ENDIAN).putInt(8, 9);
        Files.write(f, version);
        assertEquals(f + ": at byte 8: unsupported format version 9 (this FaceFit reads 1)",
                assertThrows(FaceSpaceFormatException.class, () -> FaceSpaceIO.read(f)).getMessage());
        byte[] longer = Arrays.copyOf(good, good.length + 3);
        Files.write(f, longer);
        assertEquals(f + ": at byte " + good.length + ": 3 bytes after the last space",
                assertThrows(FaceSpaceFormatException.class, () -> FaceSpaceIO.read(f)).getMessage());
    }
}
