package dev.kitsuke.ui;

import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;

/**
 * Project dialogs that answer as a test says and never block: "Save changes?" takes the next queued answer
 * (else a default), a moved body is found where the test put it, file choosers are cancelled, recovery is
 * declined unless the test says, and errors are either failures or noted for the test to check.
 */
final class ScriptedDialogs implements ProjectDialogs {
    /** Answers to "Save changes?", next first. */
    final Deque<Answer> answers = new ArrayDeque<>();
    /** Error dialogs shown, "title: line" (when they are noted rather than failures). */
    final List<String> errors = new ArrayList<>();
    /** Where a moved body file is, or null. */
    volatile Path movedBody;
    /** Whether an offer of lost work is taken (else declined). */
    volatile boolean recover;
    private final Answer otherwise;
    private final boolean failOnError;

    /**
     * @param otherwise   the answer to "Save changes?" when none is queued
     * @param failOnError whether an error dialog fails the test (else it is noted in {@link #errors})
     */
    ScriptedDialogs(Answer otherwise, boolean failOnError) {
        this.otherwise = otherwise;
        this.failOnError = failOnError;
    }

    @Override
    public Answer askSave(String name) {
        return answers.isEmpty() ? otherwise : answers.pop();
    }

    @Override
    public Path chooseOpen() {
        return null;
    }

    @Override
    public Path choosePattern() {
        return null;
    }

    @Override
    public Path chooseSave(Path suggested) {
        return null;
    }

    @Override
    public Path locateBody(Path expected) {
        return movedBody;
    }

    @Override
    public boolean offerRecovery(String what) {
        return recover;
    }

    @Override
    public void error(String title, String line) {
        if (failOnError) throw new AssertionError(title + ": " + line);
        errors.add(title + ": " + line);
    }
}
