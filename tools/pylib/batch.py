"""One way to run a batch: N independent jobs (each one usually a subprocess: a walk, a campaign, a
design) on K worker threads, the results in the jobs' order, with the progress on stderr.

    for result in batch.run(walk, jobs, workers=a.jobs, desc="harsh-sweep", unit="walk"):
        ...

Progress: on a terminal a tqdm bar (done/total, rate, elapsed, time left); on a log, where a bar's
carriage returns garble the file, one line at most every 2 s and the last one:
"DESC: 12/40 walks, 35 s elapsed, ~82 s left". An exception in a job is raised where its result
is taken, after the jobs already started have finished (as Executor.map)."""

import sys
import time
from concurrent.futures import ThreadPoolExecutor


class Progress:
    """done/total of a batch on a stream (see the module's text). A subclass may say more on each
    line (detail: text before and after "done/total units") and when the batch is finished."""

    def __init__(self, desc, total, unit="job", out=None, every_s=2.0):
        self.desc, self.total, self.unit, self.out, self.every_s = desc, total, unit, out or sys.stderr, every_s
        self.start = time.time()
        self.last = self.start
        self.done = 0
        self.bar = None
        if getattr(self.out, "isatty", lambda: False)():
            from tqdm import tqdm

            self.bar = tqdm(total=total, desc=desc, unit=unit, file=self.out, mininterval=0.5, dynamic_ncols=True)

    def detail(self, elapsed_s):
        """(text before, text after) done/total on a log line; both, joined, beside the bar."""
        return "", ""

    def finished(self):
        return self.done >= self.total

    def add(self, n=1, force=False):
        self.done += n
        now = time.time()
        t = now - self.start
        before, after = self.detail(t)
        if self.bar is not None:
            if before or after:
                self.bar.set_postfix_str(before + after.lstrip(", "), refresh=False)
            self.bar.update(n)
            if self.finished():
                self.close()
            return
        if force or now - self.last >= self.every_s or self.finished():
            self.last = now
            left = (self.total - self.done) * t / self.done if self.done else float("nan")
            print(
                f"{self.desc}: {before}{self.done}/{self.total} {self.unit}s{after}, {t:.0f} s elapsed, "
                f"~{left:.0f} s left",
                file=self.out,
                flush=True,
            )

    def close(self):
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def run(fn, jobs, workers, desc=None, unit="job", out=None, progress=True):
    """Yields fn(job) for each job, in the jobs' order, computed on max(1, workers) threads.
    progress: False for none (also when desc is None)."""
    jobs = list(jobs)
    bar = Progress(desc, len(jobs), unit, out) if progress and desc and jobs else None
    with ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        futures = [pool.submit(fn, job) for job in jobs]
        try:
            for f in futures:
                r = f.result()
                if bar:
                    bar.add()
                yield r
        finally:
            if bar:
                bar.close()
