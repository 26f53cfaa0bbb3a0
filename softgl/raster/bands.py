"""The band threads' work in primitive order: a launch handed to them (``behind``), each band of
rows on its own thread after what that band was given before, while the program goes on (the
next access to the buffers waits for it: Context.finish_drawing).  (softgl._parallel.band_thread:
the threads; softgl.raster.triangles: the launches.)"""
from .._parallel import band_thread, run_part, thread_count


# At most this many launches are handed on and not done: each holds its vertices (and a
# two-pass draw its planes) until it has run, so that memory stays bounded while the program
# draws on (the oldest is waited for, the others go on).
MAX_BEHIND = 4


def behind(ctx, kernel, args, split, run=None):
    """Run the launch ``kernel(*args, part, parts)`` on the band threads
    (softgl._parallel.band_thread) after what they were given already, while this thread goes
    on (the next access to the buffers waits for it: Context.finish_drawing): band b of its
    rows on thread b when ``split``, else whole on thread 0 once every band is done with what
    came before; now, on this thread, when softgl runs on one thread.  ``run`` replaces
    softgl._parallel.run_part as what runs a part.  With MAX_BEHIND launches not done it first
    waits for the oldest."""
    run = run or run_part
    previous, bands = ctx.inflight, thread_count()
    if previous is not None and (bands <= 1 or len(previous.futures) != bands):
        ctx.inflight = None
        previous.result()                  # (first what the threads were given)
        previous = None
    if bands <= 1:
        run(kernel, args, 0, 1)
        return
    before = previous.futures if previous is not None else [None] * bands
    if split:
        futures = [band_thread(b).submit(after, (before[b],), kernel, args, b, bands, run)
                   for b in range(bands)]
    else:
        futures = [band_thread(0).submit(after, before, kernel, args, 0, 1, run)] * bands
    older = previous.older + (previous.futures,) if previous is not None else ()
    if len(older) >= MAX_BEHIND:
        for f in set(older[0]):
            f.result()                     # (the oldest launch: its arrays are then let go)
        older = older[1:]
    ctx.inflight = Bands(futures, older)


class Bands:
    """The queued launches handed to the band threads: for each band, the Future of the last
    launch that writes its rows, and those of the launches before it that may not be done
    (``older``, oldest first, fewer than MAX_BEHIND)."""

    __slots__ = ("futures", "older")

    def __init__(self, futures, older=()):
        self.futures = futures
        self.older = older

    @property
    def count(self):
        """How many launches may not be done."""
        return len(self.older) + 1

    def result(self):
        """Wait for every band; then re-raise the first failure, if any."""
        error = None
        for f in self.futures:
            try:
                f.result()
            except BaseException as e:     # noqa: B036 (re-raised below, once all are done)
                error = error or e
        if error is not None:
            raise error


def after(before, kernel, args, part, parts, run=run_part):
    """On a band thread: ``run`` the part once the launches before it (the Futures ``before``)
    are done."""
    for f in set(before):
        if f is not None:
            f.result()             # (the rows' earlier launches; their failure, if any)
    run(kernel, args, part, parts)
