package org.facefit.render;

import static org.junit.jupiter.api.Assertions.*;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.facefit.cli.Main;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

@Tag("gl")
class OffscreenContextTest {
    @TempDir
    java.nio.file.Path dir;

    @AfterEach
    void clearProperty() {
        System.clearProperty(OffscreenContext.API_PROPERTY);
    }

    @Test
    void givesACoreContextAndRefusesASecondOneWhileOpen() {
        try (OffscreenContext c = OffscreenContext.create()) {
            assertTrue(c.capabilities().OpenGL33, c.version());
            assertTrue(c.version().contains("Core") || c.capabilities().OpenGL33, c.version());
            assertThrows(IllegalStateException.class, OffscreenContext::create);
        }
        // Closed: a new one can be had.
        try (OffscreenContext c = OffscreenContext.create()) {
            assertFalse(c.renderer().isBlank());
        }
    }

    @Test
    void aContextIsBoundToItsThread() throws Exception {
        try (OffscreenContext c = OffscreenContext.create()) {
            Throwable[] seen = new Throwable[1];
            Thread t = new Thread(() -> {
                try {
                    c.renderer();
                } catch (Throwable e) {
                    seen[0] = e;
                }
            });
            t.start();
            t.join();
            assertInstanceOf(IllegalStateException.class, seen[0]);
        }
    }

    @Test
    void anUnknownApiIsOneLineFromTheLibraryAndFromTheCommand() {
        System.setProperty(OffscreenContext.API_PROPERTY, "vulkan");
        GlUnavailableException e = assertThrows(GlUnavailableException.class, OffscreenContext::create);
        assertTrue(e.getMessage().contains(OffscreenContext.API_PROPERTY), e.getMessage());
        assertFalse(e.getMessage().contains("\n"));

        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"render", "--out", dir.resolve("x.png").toString()},
                new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        String msg = err.toString(StandardCharsets.UTF_8);
        assertEquals(1, code, msg);
        assertEquals(1, msg.strip().lines().count(), msg);
        assertTrue(msg.contains(OffscreenContext.API_PROPERTY), msg);
    }
}
