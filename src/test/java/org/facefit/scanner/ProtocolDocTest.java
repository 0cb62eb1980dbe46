package org.facefit.scanner;

import org.junit.jupiter.api.Test;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.*;

/** The byte-exact examples of docs/scanner-protocol.md §6 decode as valid frames with the documented fields. */
class ProtocolDocTest {
    static final int DOCUMENTED_EXAMPLES = 15;

    @Test
    void everyDocumentedExampleDecodes() throws Exception {
        List<String> lines = Files.readAllLines(Path.of("docs/scanner-protocol.md"));
        FramingTest.Collect c = new FramingTest.Collect();
        FrameDecoder d = new FrameDecoder(c);
        int examples = 0;
        for (String l : lines) {
            if (!l.startsWith("A5 ")) continue;
            String[] hex = l.trim().split(" ");
            byte[] b = new byte[hex.length];
            for (int i = 0; i < hex.length; i++) b[i] = (byte) Integer.parseInt(hex[i], 16);
            d.feed(b, 0, b.length);
            examples++;
        }
        d.flushStale();
        assertEquals(DOCUMENTED_EXAMPLES, examples);
        assertTrue(c.errors.isEmpty(), () -> "errors: " + c.errors);
        assertEquals(DOCUMENTED_EXAMPLES, c.frames.size());
        Messages.Ident id = Messages.Ident.decode(c.frames.get(1).payload());
        assertEquals("ZS-1", id.model());
        assertEquals(-150.0, id.yMinMm(), 1e-9);
        Messages.RangeProfile rp = Messages.RangeProfile.decode(c.frames.get(7).payload());
        assertEquals(101.23, rp.radiusMm(0), 1e-9);
        assertTrue(Double.isNaN(rp.radiusMm(1)));
        assertEquals(17, Messages.ResendRequest.decode(c.frames.get(11).payload()).step());
        assertEquals(ErrorCode.MOTOR_STALL, Messages.ErrorReport.decode(c.frames.get(14).payload()).code());
        assertEquals(1087, c.frames.get(10).seq());
    }
}
