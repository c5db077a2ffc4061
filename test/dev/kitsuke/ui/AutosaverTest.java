package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.project.BodyRef;
import dev.kitsuke.project.Project;
import dev.kitsuke.project.ProjectReader;
import dev.kitsuke.project.RecoveryLock;
import dev.kitsuke.project.Settings;
import dev.kitsuke.wrap.StrokeSet;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Autosave writes unsaved work to the window's recovery file, holding it; a file another window holds is skipped, said once. */
class AutosaverTest {
    @TempDir
    Path dir;

    @Test
    void aFileAnotherWindowHoldsIsSkippedSaidOnceAndWrittenOnceItIsFree() throws Exception {
        Path target = dir.resolve("p.kitsuke.recovery");
        Project work = new Project(BodyRef.defaultBody(), DefaultScene.create().pattern(), StrokeSet.EMPTY, null, null, null, Settings.defaults());
        List<String> said = new ArrayList<>();
        RecoveryLock mine = new RecoveryLock(), other = new RecoveryLock();
        Autosaver a = new Autosaver(new Autosaver.Source() {
            private final Object version = new Object();

            @Override
            public Object version() {
                return version;
            }

            @Override
            public boolean dirty() {
                return true;
            }

            @Override
            public Project gather(Path to) {
                return work;
            }
        }, () -> target, said::add, mine);
        try {
            assertThat(other.hold(target)).isTrue();
            for (int tick = 0; tick < 3; tick++) {
                var write = Edt.call(a::saveNow);
                assertThat(write).as("tick %d: the work is still not kept, so each tick tries", tick).isNotNull();
                write.get();
                // the skip's report comes on the event thread
                SwingUtilities.invokeAndWait(() -> { });
            }
            assertThat(said).hasSize(1);
            assertThat(said.get(0)).startsWith("Autosave skipped: another open window autosaves to " + target);
            assertThat(target).doesNotExist();
            // the other window closes: the next tick writes, and holds the file
            other.close();
            Edt.call(a::saveNow).get();
            assertThat(ProjectReader.read(target)).isEqualTo(work);
            assertThat(RecoveryLock.held(target)).isTrue();
            assertThat(Edt.call(a::saveNow)).as("written: nothing new to write").isNull();
        } finally {
            a.stop();
            mine.close();
            other.close();
        }
    }
}
