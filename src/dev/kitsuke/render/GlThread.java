package dev.kitsuke.render;

import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.TimeUnit;

/**
 * The one thread that owns a GL context. Every GL call runs on it, in the order submitted.
 */
final class GlThread implements AutoCloseable {
    private final ExecutorService executor;
    private final GlContext context;

    private GlThread(ExecutorService executor, GlContext context) {
        this.executor = executor;
        this.context = context;
    }

    /**
     * Starts the thread and opens a context on it.
     *
     * @return the running thread
     * @throws GlUnavailableException when no context can be made; the thread is then stopped
     */
    static GlThread start() throws GlUnavailableException {
        ExecutorService executor = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "kitsuke-gl");
            t.setDaemon(true);
            return t;
        });
        try {
            return new GlThread(executor, executor.submit(GlContext::open).get());
        } catch (ExecutionException e) {
            executor.shutdown();
            Throwable cause = e.getCause();
            if (cause instanceof GlUnavailableException gl) throw gl;
            // the user's mistake (a mistyped kitsuke.gl) is told as such
            if (cause instanceof dev.kitsuke.io.BadInputException bad) throw bad;
            throw new GlUnavailableException(cause.getClass().getSimpleName() + ": " + cause.getMessage());
        } catch (InterruptedException e) {
            executor.shutdown();
            Thread.currentThread().interrupt();
            throw new GlUnavailableException("interrupted while opening the context");
        }
    }

    /** @return the context's description */
    String description() {
        return context.description();
    }

    /**
     * Runs a job on the GL thread.
     *
     * @param job the job; it may call GL
     * @param <T> its result type
     * @return its result, when done; fails when the thread is closed
     */
    <T> CompletableFuture<T> submit(Callable<T> job) {
        CompletableFuture<T> result = new CompletableFuture<>();
        try {
            executor.execute(() -> {
                try {
                    result.complete(job.call());
                } catch (Throwable t) {
                    result.completeExceptionally(t);
                }
            });
        } catch (RejectedExecutionException e) {
            result.completeExceptionally(new IllegalStateException("the GL thread is closed"));
        }
        return result;
    }

    /**
     * Runs a job on the GL thread and returns nothing.
     *
     * @param job the job
     * @return done when the job is
     */
    CompletableFuture<Void> run(Runnable job) {
        return submit(() -> {
            job.run();
            return null;
        });
    }

    /** Runs the jobs already submitted, closes the context on its thread, and stops the thread; again does nothing. */
    @Override
    public synchronized void close() {
        if (executor.isShutdown()) return;
        executor.execute(context::close);
        executor.shutdown();
        try {
            executor.awaitTermination(10, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
