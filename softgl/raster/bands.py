"""The band threads' work in primitive order: a launch handed to them (``behind``) runs in parts,
each a band of rows, while the program goes on (the next access to the buffers waits for it:
Context.finish_drawing).  (softgl._parallel.band_pool: the threads; softgl.raster.triangles: the
launches.)

The rows are dealt to FINE x threads fine bands (rows r with (r // BAND_ROWS) % fine == k).  A
launch runs whole (1 part), a part per thread, or a part per fine band: part p of n covers the
fine bands k with k % n == p, and waits for the last part before it on each of them.  Any free
pool thread takes the next part, so that the parts of a launch of large triangles (a part per
fine band) spread over the threads as they are free: a slower core (one vCPU here ran the same
band work up to 60% slower than the other) draws fewer of them, where with a band per thread
the other would wait for it at the end.  A launch run whole waits for every part before it
anyway: those run one after another on a thread of their own (no pool thread to wake for each)."""
from .._parallel import hand_to_bands, run_part, thread_count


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
    futures = []
    for p in range(parts):
        covered = range(p, fine, parts)
        before = tuple({last[k] for k in covered if last[k] is not None})
        f = hand_to_bands(threads if parts > 1 else 1, after, before, kernel, args, p, parts,
                          run)
        for k in covered:
            last[k] = f
        futures.append(f)
    older = previous.older + (previous.futures,) if previous is not None else ()
    if len(older) >= MAX_BEHIND:
        for f in older[0]:
            f.result()                     # (the oldest launch: its arrays are then let go)
        older = older[1:]
    ctx.inflight = Bands(last, futures, older)


class Bands:
    """The launches handed to the band threads: for each fine band, the Future of the last
    part that writes its rows (``last``); the Futures of the last launch's parts, and those of
    the launches before it that may not be done (``older``, oldest first, fewer than
    MAX_BEHIND)."""

    __slots__ = ("last", "futures", "older")

    def __init__(self, last, futures, older=()):
        self.last = last
        self.futures = futures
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


def after(before, kernel, args, part, parts, run=run_part):
    """On a band thread: ``run`` the part once the parts before it on its rows (the Futures
    ``before``) are done."""
    for f in before:
        f.result()                 # (the rows' earlier launches; their failure, if any)
    run(kernel, args, part, parts)
