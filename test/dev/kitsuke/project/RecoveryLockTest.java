package dev.kitsuke.project;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A recovery file that an open window autosaves to is not offered as lost work, in this process or another. */
class RecoveryLockTest {
    @TempDir
    Path dir;

    @Test
    void aHeldRecoveryFileIsNotFoundUntilItsWindowLetsGo() throws Exception {
        Path user = dir.resolve("user"), live = RecoveryFiles.untitled(user, 7);
        RecoveryFiles.write(Projects.minimal(), live);
        try (RecoveryLock lock = new RecoveryLock()) {
            assertThat(lock.hold(live)).isTrue();
            // its own window deletes it, once saved
            Path other = RecoveryFiles.untitled(user, 70);
            RecoveryFiles.write(Projects.minimal(), other);
            assertThat(lock.hold(other)).isTrue();
            assertThat(RecoveryFiles.deleteOwn(other, lock)).isTrue();
            assertThat(lock.hold(live)).isTrue();
            assertThat(new RecoveryLock().hold(live)).as("a second window of the same process").isFalse();
            assertThat(RecoveryFiles.find(user, List.of(), null)).isEmpty();
            assertThat(RecoveryLock.held(live)).isTrue();
            // deleting it as a declined offer would leaves the lock of the window that holds it
            RecoveryLock.deleteLeftOver(live);
            assertThat(RecoveryLock.held(live)).isTrue();
        }
        assertThat(RecoveryFiles.find(user, List.of(), null)).containsExactly(live.toAbsolutePath());
        assertThat(Files.exists(live.resolveSibling(live.getFileName() + RecoveryLock.SUFFIX))).isFalse();
    }

    @Test
    void anotherProcesssFileIsHiddenWhileItRunsAndOfferedOnceItDies() throws Exception {
        Path user = dir.resolve("user"), live = RecoveryFiles.untitled(user, 8);
        RecoveryFiles.write(Projects.minimal(), live);
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), Holder.class.getName(), live.toString())
                .redirectErrorStream(true).start();
        try (var lines = new BufferedReader(new InputStreamReader(p.getInputStream()))) {
            assertThat(lines.readLine()).isEqualTo("held");
            assertThat(RecoveryFiles.find(user, List.of(), null)).isEmpty();
            assertThat(new RecoveryLock().hold(live)).isFalse();
            // a window here with the same project saving or closing leaves the other's unsaved work alone
            try (RecoveryLock mine = new RecoveryLock()) {
                assertThat(RecoveryFiles.deleteOwn(live, mine)).isFalse();
                assertThat(live).exists();
            }
        } finally {
            // a crash: the system lets go of the lock, and the work is offered
            p.destroyForcibly();
            p.waitFor(30, TimeUnit.SECONDS);
        }
        assertThat(RecoveryFiles.find(user, List.of(), null)).containsExactly(live.toAbsolutePath());
        assertThat(RecoveryFiles.delete(live)).isTrue();
        try (var left = Files.list(user)) {
            assertThat(left).as("the crashed window's lock file goes with its recovery file").isEmpty();
        }
    }

    /** A window of another process that holds a recovery file until it is killed. */
    public static final class Holder {
        public static void main(String[] args) throws Exception {
            RecoveryLock lock = new RecoveryLock();
            System.out.println(lock.hold(Path.of(args[0])) ? "held" : "not held");
            System.out.flush();
            Thread.sleep(60_000);
        }
    }
}
