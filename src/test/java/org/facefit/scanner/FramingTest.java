package org.facefit.scanner;

import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.*;

class FramingTest {
    /** Fraction of random garbage frames the decoder may accept: a false CRC-16 match is 1/65536 per try. */
    static final double TOL_FALSE_ACCEPT_PER_START = 1.0 / 65536 * 4;

    static final class Collect implements FrameDecoder.Listener {
        final List<Frame> frames = new ArrayList<>();
        final List<DecodeError> errors = new ArrayList<>();

        @Override
        public void onFrame(Frame frame) {
            frames.add(frame);
        }

        @Override
        public void onError(DecodeError error) {
            errors.add(error);
        }
    }

    @Test
    void crcCheckValue() {
        // The published check value of CRC-16/CCITT-FALSE.
        byte[] s = "123456789".getBytes(StandardCharsets.US_ASCII);
        assertEquals(0x29B1, Crc16.of(s, 0, s.length));
    }

    @Test
    void documentedIdentifyExampleIsByteExact() {
        // docs/scanner-protocol.md §6 example 1: IDENTIFY, seq 0, no payload.
        byte[] f = FrameCodec.encode(FrameType.IDENTIFY, 0, new byte[0]);
        byte[] crcInput = {0x01, 0x00, 0x00, 0x00, 0x00};
        int crc = Crc16.of(crcInput, 0, crcInput.length);
        assertArrayEquals(new byte[] {(byte) 0xA5, 0x01, 0x00, 0x00, 0x00, 0x00, (byte) (crc >> 8), (byte) crc}, f);
    }

    @Test
    void roundTripOfEveryMessage() throws ProtocolException {
        Collect c = new Collect();
        FrameDecoder d = new FrameDecoder(c);
        Messages.RangeProfile rp = new Messages.RangeProfile(7, 10, new boolean[] {true, false, true, true, true, true, true, true, true, false},
                new int[] {1, 0, 3, 4, 5, 6, 7, 8, 65535, 0});
        Messages.Ident id = new Messages.Ident("M", "F", 3600, 1024, 7, -120.5, 130.25, 2);
        byte[][] frames = {
                FrameCodec.encode(FrameType.RANGE_PROFILE, 1, rp.encode()),
                FrameCodec.encode(FrameType.IDENT, 2, id.encode()),
                FrameCodec.encode(FrameType.TEXTURE_STRIP, 3, new Messages.TextureStrip(7, 2, new int[] {0x123456, 0xABCDEF}).encode()),
        };
        for (byte[] f : frames) d.feed(f, 0, f.length);
        assertEquals(3, c.frames.size());
        assertTrue(c.errors.isEmpty());
        Messages.RangeProfile back = Messages.RangeProfile.decode(c.frames.get(0).payload());
        assertArrayEquals(rp.valid(), back.valid());
        assertEquals(65535, back.radiusCounts()[8]);
        assertEquals(id, Messages.Ident.decode(c.frames.get(1).payload()));
        assertArrayEquals(new int[] {0x123456, 0xABCDEF}, Messages.TextureStrip.decode(c.frames.get(2).payload()).rgb());
    }

    @Test
    void resynchronisesAfterGarbageAndReportsOffsets() {
        Collect c = new Collect();
        FrameDecoder d = new FrameDecoder(c);
        byte[] good = FrameCodec.encode(FrameType.ACK, 5, new Messages.Ack(1, 3).encode());
        byte[] garbage = {0x11, (byte) 0xA5, 0x22, 0x33};
        byte[] stream = new byte[good.length * 2 + garbage.length];
        System.arraycopy(good, 0, stream, 0, good.length);
        System.arraycopy(garbage, 0, stream, good.length, garbage.length);
        System.arraycopy(good, 0, stream, good.length + garbage.length, good.length);
        for (byte b : stream) d.feed(new byte[] {b}, 0, 1); // byte by byte: the worst case for a decoder
        d.flushStale();
        assertEquals(2, c.frames.size());
        assertEquals(good.length + garbage.length, c.frames.get(1).streamOffset());
        assertEquals(1, c.frames.get(1).frameNumber());
        assertFalse(c.errors.isEmpty());
        assertEquals(good.length, c.errors.get(0).streamOffset(), "the first error starts right after frame 0");
        assertTrue(c.errors.get(0).message().contains("at byte " + good.length), c.errors.get(0).message());
    }

    @Test
    void badCrcAndBadLengthAreCountedAndRejected() {
        Collect c = new Collect();
        FrameDecoder d = new FrameDecoder(c);
        byte[] f = FrameCodec.encode(FrameType.PROGRESS, 9, new Messages.Progress(2, 1, 90).encode());
        byte[] bad = f.clone();
        bad[bad.length - 1] ^= 0x40;
        byte[] longLen = {(byte) 0xA5, (byte) 0x85, 0, 1, (byte) 0xFF, (byte) 0xFF};
        d.feed(bad, 0, bad.length);
        d.feed(longLen, 0, longLen.length);
        d.feed(f, 0, f.length);
        assertEquals(1, c.frames.size());
        assertEquals(1, d.badCrcCount());
        assertEquals(1, d.badLengthCount());
        assertEquals(bad.length + longLen.length, c.frames.get(0).streamOffset());
    }

    @Test
    void droppedByteIsDetectedWhenTheLineGoesIdle() {
        Collect c = new Collect();
        FrameDecoder d = new FrameDecoder(c);
        byte[] f = FrameCodec.encode(FrameType.TEXTURE_STRIP, 1, new Messages.TextureStrip(0, 200, new int[200]).encode());
        byte[] cut = Arrays.copyOf(f, f.length / 2); // lost its second half
        byte[] done = FrameCodec.encode(FrameType.SCAN_DONE, 2, new Messages.ScanDone(90, 90).encode());
        d.feed(cut, 0, cut.length);
        d.feed(done, 0, done.length);
        // SCAN_DONE is shorter than the damaged frame's remaining length: hidden until idle.
        assertEquals(0, c.frames.size());
        d.flushStale();
        assertEquals(1, c.frames.size());
        assertEquals(FrameType.SCAN_DONE, c.frames.get(0).type());
    }

    @Test
    void randomGarbageNeverThrowsAndRarelyPassesTheCrc() {
        Random rnd = new Random(42);
        Collect c = new Collect();
        FrameDecoder d = new FrameDecoder(c);
        byte[] chunk = new byte[997];
        long total = 0;
        for (int i = 0; i < 200; i++) {
            rnd.nextBytes(chunk);
            d.feed(chunk, 0, chunk.length);
            total += chunk.length;
        }
        d.flushStale();
        assertEquals(total, d.bytesReceived());
        assertEquals(0, d.pending());
        long starts = total / 256; // expected number of 0xA5 bytes
        assertTrue(c.frames.size() <= Math.max(1, starts * TOL_FALSE_ACCEPT_PER_START * 10),
                "random bytes accepted as frames: " + c.frames.size());
        // And a good frame after all that garbage still decodes.
        byte[] f = FrameCodec.encode(FrameType.ACK, 1, new Messages.Ack(0, 1).encode());
        int before = c.frames.size();
        d.feed(f, 0, f.length);
        d.flushStale();
        assertTrue(c.frames.size() > before);
        assertEquals(FrameType.ACK, c.frames.get(c.frames.size() - 1).type());
    }

    @Test
    void faultSpecParsesAndRejectsNonsense() {
        FaultPlan p = FaultPlan.parse("drop:0.01,crc:0.02,stall@12,disconnect@40,seed:9");
        assertEquals(0.01, p.dropRate());
        assertEquals(0.02, p.crcRate());
        assertEquals(12, p.stallAtStep());
        assertEquals(40, p.disconnectAtStep());
        assertEquals(9, p.seed());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> FaultPlan.parse("drop:2"));
        assertTrue(e.getMessage().contains("[0, 1]"));
        assertThrows(IllegalArgumentException.class, () -> FaultPlan.parse("wobble:1"));
    }
}
