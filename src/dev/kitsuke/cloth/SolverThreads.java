package dev.kitsuke.cloth;

import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.LockSupport;
import java.util.function.IntConsumer;

/**
 * A fixed team of threads that runs the parts of a solver phase together: {@link #run} calls
 * {@code part.accept(k)} once for each k = 0 .. parts - 1 and returns when all are done. The caller takes
 * part in the work; each thread claims the next part left, so a thread the system does not run at the
 * moment only delays the parts it already claimed. The phases hand each part a disjoint range of
 * elements, so the results depend neither on the team's size nor on which thread ran which part.
 * <p>
 * A run allocates nothing (the relaxation's iterations stay allocation-free): waiting threads spin
 * briefly, then park, and are woken by {@link LockSupport#unpark}. Close the team to end its threads
 * (daemons, so a team left open does not keep the program alive); a closed team runs the parts on the
 * caller's thread alone, so a relaxer still holding it keeps working. Runs from several threads (relaxers
 * sharing a team) take turns, one run at a time.
 */
public final class SolverThreads implements AutoCloseable {
    /**
     * How long a waiting thread spins before it parks, nanoseconds: long enough for the phases that follow
     * each other within an iteration, short enough that the workers do not spin through the phases that
     * stay on one thread (a processor is left for the window and the renderer).
     */
    private static final long SPIN_NANOS = 50_000;
    private final Thread[] workers;
    /** The run's generation (high 32 bits) and the next part to claim (low 32 bits). */
    private final AtomicLong claim = new AtomicLong();
    /** Parts of the current run finished. */
    private final AtomicInteger done = new AtomicInteger();
    private volatile IntConsumer task;
    private volatile int parts;
    private volatile boolean closed;
    private volatile Thread caller;
    private volatile Throwable failure;

    /**
     * @param count threads in the team, the caller's included (1: the caller alone, no thread is started)
     */
    public SolverThreads(int count) {
        if (count < 1) throw new IllegalArgumentException("a team needs at least 1 thread, not " + count);
        workers = new Thread[count - 1];
        for (int k = 1; k < count; k++) {
            Thread t = new Thread(this::work, "kitsuke-solver-" + k);
            t.setDaemon(true);
            workers[k - 1] = t;
            t.start();
        }
    }

    /**
     * The most threads {@link #ofProcessors()} uses: past this the phases that stay on one thread (the
     * strain limit, gravity, the bones) take most of an iteration.
     */
    public static final int MOST = 4;

    /** @return a team of as many threads as the program has processors, at most {@value #MOST} */
    public static SolverThreads ofProcessors() {
        return new SolverThreads(Math.max(1, Math.min(MOST, Runtime.getRuntime().availableProcessors())));
    }

    /**
     * @param threads a thread count, or "all" for {@link #ofProcessors()}
     * @return the team
     * @throws IllegalArgumentException when threads is neither
     */
    public static SolverThreads of(String threads) {
        return "all".equals(threads) ? ofProcessors() : new SolverThreads(Integer.parseInt(threads));
    }

    /** @return the threads in the team, the caller's included */
    public int count() {
        return workers.length + 1;
    }

    /**
     * Runs every part and waits for all.
     *
     * @param parts how many parts
     * @param part  the phase, given the part's number
     * @throws RuntimeException what a part threw (the first seen), after all parts ended
     */
    public synchronized void run(int parts, IntConsumer part) {
        if (closed || workers.length == 0 || parts == 1) {
            for (int k = 0; k < parts; k++) part.accept(k);
            return;
        }
        caller = Thread.currentThread();
        failure = null;
        done.set(0);
        task = part;
        this.parts = parts;
        // publishing the new generation with part 0 next opens the run to the workers
        claim.set(((claim.get() >>> 32) + 1) << 32);
        for (Thread t : workers) LockSupport.unpark(t);
        claimParts();
        // an interrupt would make park return at once: wait it out, then set it again
        boolean interrupted = false;
        long until = System.nanoTime() + SPIN_NANOS;
        while (done.get() < parts) {
            if (System.nanoTime() < until) {
                Thread.onSpinWait();
            } else {
                LockSupport.park(this);
                interrupted |= Thread.interrupted();
            }
        }
        // the task holds the solver's arrays: let them go with the garment
        task = null;
        if (interrupted) Thread.currentThread().interrupt();
        Throwable f = failure;
        if (f instanceof RuntimeException r) throw r;
        if (f instanceof Error e) throw e;
    }

    /** Claims and runs parts of the current run until none is left. */
    private void claimParts() {
        while (true) {
            long c = claim.get();
            // read after the claim: a task of this generation (it is replaced only once all its parts are done)
            IntConsumer t = task;
            int n = parts, k = (int) c;
            if (k >= n) return;
            if (!claim.compareAndSet(c, c + 1)) continue;
            try {
                t.accept(k);
            } catch (Throwable e) {
                if (failure == null) failure = e;
            }
            if (done.incrementAndGet() == n) LockSupport.unpark(caller);
        }
    }

    private void work() {
        long seen = 0;
        while (true) {
            long until = System.nanoTime() + SPIN_NANOS;
            while ((claim.get() >>> 32) == seen && !closed) {
                if (System.nanoTime() < until) Thread.onSpinWait();
                else LockSupport.park(this);
            }
            if (closed) return;
            seen = claim.get() >>> 32;
            claimParts();
        }
    }

    /** Ends the team's threads; runs after this take place on the caller's thread. */
    @Override
    public void close() {
        if (closed) return;
        closed = true;
        for (Thread t : workers) LockSupport.unpark(t);
    }
}
