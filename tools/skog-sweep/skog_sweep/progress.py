"""Progress of a sweep on standard error: a bar redrawn in place on a
terminal, else one line per finished run (for logs)."""
import sys
import time


class Progress:
    def __init__(self, total, label, stream=None):
        self.total = total
        self.label = label
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty()
        self.t0 = time.monotonic()
        self.done = self.failed = 0
        self.extra = ""

    def elapsed(self):
        s = int(time.monotonic() - self.t0)
        return f"{s // 60}:{s % 60:02d}"

    def draw(self):
        if not self.tty:
            return
        width = 30
        fill = width * (self.done + self.failed) // max(self.total, 1)
        bar = "#" * fill + "." * (width - fill)
        failed = f", {self.failed} failed" if self.failed else ""
        self.stream.write(f"\r{self.label} [{bar}] {self.done + self.failed}/{self.total}{failed}"
                          f" {self.elapsed()}{self.extra}\033[K")
        self.stream.flush()

    def finished(self, run_id, ok, seconds=None):
        if ok:
            self.done += 1
        else:
            self.failed += 1
        if not self.tty:
            took = f" ({seconds:.1f} s)" if seconds is not None else ""
            self.stream.write(f"skog-sweep: [{self.done + self.failed}/{self.total}] {run_id} "
                              f"{'complete' if ok else 'failed'}{took}\n")
            self.stream.flush()
        self.draw()

    def set(self, done, failed, extra=""):
        """For engines that learn progress by polling (Slurm)."""
        changed = (done, failed) != (self.done, self.failed)
        self.done, self.failed, self.extra = done, failed, extra
        if self.tty:
            self.draw()
        elif changed:
            self.stream.write(f"skog-sweep: {done + failed}/{self.total} finished, {failed} failed{extra}\n")
            self.stream.flush()

    def close(self):
        if self.tty:
            self.draw()
            self.stream.write("\n")
            self.stream.flush()
