"""The band threads' work in primitive order: a launch handed to them (``behind``) runs in parts,
each a band of rows, while the program goes on (the next access to the buffers waits for it:
Context.finish_drawing).  (softgl._parallel.band_pool: the threads; softgl.raster.triangles: the
launches.)

The rows are dealt to FINE x threads fine bands (rows r with (r // BAND_ROWS) % fine == k).  A
launch runs whole (1 part), a part per thread, or a part per fine band: part p of n covers the
fine bands k with k % n == p, and runs once the last part before it on each of them is done.
A free band thread takes the next part, and so does the program's thread while it waits for
them (glFinish, a pixel read, MAX_BEHIND), so that the parts of a launch of large triangles (a
part per fine band) spread over the threads as they are free: a slower core (one vCPU here
ran the same band work up to 60% slower than the other) draws fewer of them, where with a band
per thread the other would wait for it at the end.  A launch run whole waits for every part
before it: the thread that finished the last of those takes it (no thread woken for each)."""
from .._parallel import band_pool, run_part, thread_count


# At most this many launches are handed on and not done: each holds its vertices (and a
# two-pass draw its planes) until it has run, so that memory stays bounded while the program
# draws on (the oldest is waited for, the others go on).
MAX_BEHIND = 4
FINE = 4                 # fine bands per thread


def fine_bands():
    """How many fine bands the rows are dealt to (FINE per thread)."""
    return FINE * thread_count()


def behind(ctx, kernel, args, parts, run=None):
    """Run the launch ``kernel(*args, part, parts)`` on the band threads
    (softgl._parallel.band_pool) after what they were given already, while this thread goes on
    (the next access to the buffers waits for it: Context.finish_drawing): in ``parts`` parts
    (1: whole; else the threads or the fine bands, fine_bands()), each after the parts before
    it on its rows; now, on this thread, when softgl runs on one thread.  ``run`` replaces
    softgl._parallel.run_part as what runs a part.  With MAX_BEHIND launches not done it first
    waits for the oldest."""
    run = run or run_part
    previous, threads = ctx.inflight, thread_count()
    fine = FINE * threads
    if previous is not None and (threads <= 1 or len(previous.last) != fine):
        ctx.inflight = None
        previous.result()                  # (first what the threads were given)
        previous = None
    if threads <= 1:
        run(kernel, args, 0, 1)
        return
    if parts not in (1, threads, fine):
        parts = threads if parts > 1 else 1
    last = list(previous.last) if previous is not None else [None] * fine
    pool = band_pool(threads)
    launched = []
    for p in range(parts):
        covered = range(p, fine, parts)
        before = tuple({last[k] for k in covered if last[k] is not None})
        f = pool.submit(run, (kernel, args, p, parts), before)
        for k in covered:
            last[k] = f
        launched.append(f)
    older = previous.older + (previous.parts,) if previous is not None else ()
    if len(older) >= MAX_BEHIND:
        for f in older[0]:
            f.result()                     # (the oldest launch: its arrays are then let go)
        older = older[1:]
    ctx.inflight = Bands(last, launched, older)


class Bands:
    """The launches handed to the band threads: for each fine band, the last part
    (softgl._parallel.Part) that writes its rows (``last``); the parts of the last launch, and
    those of the launches before it that may not be done (``older``, oldest first, fewer than
    MAX_BEHIND)."""

    __slots__ = ("last", "parts", "older")

    def __init__(self, last, parts, older=()):
        self.last = last
        self.parts = parts
        self.older = older

    @property
    def count(self):
        """How many launches may not be done."""
        return len(self.older) + 1

    def result(self):
        """Wait for every part (the last on each fine band waited for those before it); then
        re-raise the first failure, if any."""
        error = None
        for f in set(self.last):
            if f is None:
                continue
            try:
                f.result()
            except BaseException as e:     # noqa: B036 (re-raised below, once all are done)
                error = error or e
        if error is not None:
            raise error
