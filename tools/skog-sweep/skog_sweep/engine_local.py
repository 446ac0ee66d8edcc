"""The local engine: N worker threads on this machine, each starting one
skog-sim at a time in its own process group. SIGINT or SIGTERM stops the
sweep: the runs in flight are killed and left unstamped (missing, so that
the next run of the sweep does them), the finished ones stay complete."""
import os
import signal
import subprocess
import threading
import time

from .progress import Progress


class Stopped(Exception):
    def __init__(self, signum):
        self.signum = signum


def run_local(ws, todo, jobs, progress=None):
    progress = progress or Progress(len(todo), "local")
    lock = threading.Lock()
    queue = list(todo)
    children = {}
    stop = threading.Event()

    def worker():
        while not stop.is_set():
            with lock:
                if not queue:
                    return
                run = queue.pop(0)
            cmd, log = ws.start(run)
            t0 = time.monotonic()
            with log:
                try:
                    with lock:
                        if stop.is_set():
                            return
                        p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
                        children[run.id] = p
                    rc = p.wait()
                except OSError as e:
                    log.write(f"skog-sweep: cannot start {cmd[0]}: {e.strerror}\n")
                    rc = 127
                finally:
                    with lock:
                        children.pop(run.id, None)
            if stop.is_set():
                return  # killed by us: neither complete nor failed
            ok = ws.finish(run, rc)
            with lock:
                progress.finished(run.id, ok, time.monotonic() - t0)

    got = []

    def on_signal(signum, frame):
        got.append(signum)
        stop.set()
        with lock:
            for p in children.values():
                try:
                    os.killpg(p.pid, signal.SIGTERM)
                except ProcessLookupError:
                    pass

    old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        threads = [threading.Thread(target=worker, daemon=True) for _ in range(max(1, min(jobs, len(todo))))]
        for t in threads:
            t.start()
        progress.draw()
        for t in threads:
            while t.is_alive():
                t.join(0.2)
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        progress.close()
    if got:
        raise Stopped(got[0])
