"""One run: its folder under the results, the skog-sim command that makes
it, and its state. A run is complete when its stamp (written last,
atomically, after skog-sim wrote its summary and CSV, each atomically)
names the same id and the same checksums of its input files as now; so a
run killed halfway, or one whose track or tyre file has changed since, is
run again, and nothing else is."""
import hashlib
import os
import re
import shutil
import subprocess
import sys

from . import keys
from .errors import SweepError, at
from .outputs import write_atomic

COMPLETE, FAILED, STALE, MISSING = "complete", "failed", "stale", "missing"
SUMMARY, CSV, LOG, STAMP, FAILMARK = "summary.txt", "run.csv", "log.txt", "done", "failed"


def default_skog_sim():
    env = os.environ.get("SKOG_SIM")
    if env:
        return env
    here = os.path.dirname(os.path.realpath(sys.argv[0]))
    beside = os.path.join(here, "skog-sim")
    if os.access(beside, os.X_OK):
        return beside
    return shutil.which("skog-sim") or "skog-sim"


class Workspace:
    """The sweep's results folder and what runs in it."""

    def __init__(self, sweep, results=None, skog_sim=None):
        self.sweep = sweep
        self.results = os.path.abspath(results or sweep.results)
        self.skog_sim = os.path.abspath(skog_sim) if skog_sim and os.sep in skog_sim else (skog_sim or default_skog_sim())
        self.sums = {}

    def run_dir(self, run):
        return os.path.join(self.results, "runs", run.id)

    def checksum(self, path):
        if path not in self.sums:
            h = hashlib.sha256()
            try:
                with open(path, "rb") as f:
                    for block in iter(lambda: f.read(1 << 20), b""):
                        h.update(block)
            except OSError as e:
                raise SweepError(f"{path}: cannot read: {e.strerror}")
            self.sums[path] = h.hexdigest()
        return self.sums[path]

    def stamp_text(self, run):
        lines = ["skog-sweep run 1", f"id {run.id}"]
        lines += [f"param {k} {run.params[k]}" for k in sorted(run.params)]
        for k in sorted(run.params):
            if keys.BY_NAME[k].kind == keys.FILE:
                lines.append(f"sha256 {k} {self.checksum(self.sweep.resolve(k, run.params[k]))}")
        return "\n".join(lines) + "\n"

    def state(self, run):
        d = self.run_dir(run)
        try:
            with open(os.path.join(d, STAMP)) as f:
                stamp = f.read()
        except OSError:
            stamp = None
        if stamp is not None:
            whole = all(os.path.isfile(os.path.join(d, n)) for n in (SUMMARY, CSV))
            return COMPLETE if whole and stamp == self.stamp_text(run) else STALE
        return FAILED if os.path.exists(os.path.join(d, FAILMARK)) else MISSING

    def check_tool(self, runs):
        """What must hold before any run starts: skog-sim is there, and it
        has --soil when a run asks for a soil."""
        exe = self.skog_sim if os.sep in self.skog_sim else shutil.which(self.skog_sim)
        if not exe or not os.access(exe, os.X_OK):
            raise SweepError(f"{self.skog_sim}: skog-sim not found (--skog-sim PATH or $SKOG_SIM)")
        if any("soil" in r.params for r in runs):
            try:
                out = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=30).stdout
            except (OSError, subprocess.SubprocessError) as e:
                raise SweepError(f"{exe}: cannot run: {e}")
            if "--soil" not in out:
                raise at(self.sweep.path, self.sweep.line_of("soil"), None, "soil", f"{exe} has no --soil option")

    def machine_for(self, run):
        """The machine file of a run: the sweep's, or, with a tyre, a copy
        with every wheel's tyre line naming that tyre by its absolute path
        (kept under inputs/, named by its content)."""
        machine = self.sweep.resolve("machine", run.params["machine"])
        if "tyre" not in run.params:
            return machine
        tyre = self.sweep.resolve("tyre", run.params["tyre"])
        if '"' in tyre:
            raise SweepError(f"{tyre}: a tyre path with a '\"' cannot go into a machine file")
        try:
            with open(machine, encoding="utf-8") as f:
                text = f.read()
        except (OSError, UnicodeDecodeError) as e:
            raise SweepError(f"{machine}: cannot read: {e}")
        out, in_wheel, count = [], False, 0
        for line in text.split("\n"):
            s = line.strip()
            if s.startswith("["):
                in_wheel = re.match(r"\[\s*wheel\b", s) is not None
            elif in_wheel and re.match(r"tyre\s*=", s):
                out.append(f"# skog-sweep: was {s}")
                line = f'tyre = "{tyre}"'
                count += 1
            out.append(line)
        if count == 0:
            raise SweepError(f"{machine}: no wheel has a tyre line for the sweep's tyre to replace")
        data = "\n".join(out)
        name = os.path.basename(machine)
        if name.endswith(".machine"):
            name = name[: -len(".machine")]
        path = os.path.join(self.results, "inputs",
                            f"{name}-{hashlib.sha256(data.encode()).hexdigest()[:12]}.machine")
        if not os.path.exists(path):
            write_atomic(path, data)
        return path

    def command(self, run):
        d = self.run_dir(run)
        p = run.params
        cmd = [self.skog_sim, "--machine", self.machine_for(run)]
        for k in keys.KEYS:
            if k.name not in p or k.option is None or k.name == "machine":
                continue
            if k.kind == keys.FLAG:
                if p[k.name] == "yes":
                    cmd.append(k.option)
            elif k.kind == keys.FILE:
                cmd += [k.option, self.sweep.resolve(k.name, p[k.name])]
            else:
                cmd += [k.option, p[k.name]]
        return cmd + ["--csv", os.path.join(d, CSV), "--summary", os.path.join(d, SUMMARY), "--quiet"]

    def start(self, run):
        """Prepares the run's folder; returns the command and the open log."""
        d = self.run_dir(run)
        os.makedirs(d, exist_ok=True)
        for n in (STAMP, FAILMARK):
            try:
                os.unlink(os.path.join(d, n))
            except FileNotFoundError:
                pass
        cmd = self.command(run)
        log = open(os.path.join(d, LOG), "w")
        log.write("# " + " ".join(cmd) + "\n")
        log.flush()
        return cmd, log

    def finish(self, run, rc):
        d = self.run_dir(run)
        if rc == 0 and all(os.path.isfile(os.path.join(d, n)) for n in (SUMMARY, CSV)):
            write_atomic(os.path.join(d, STAMP), self.stamp_text(run))
            return True
        write_atomic(os.path.join(d, FAILMARK), f"exit {rc}\n")
        return False

    def failure_line(self, run):
        """The one line that reports a failed run: its id, its exit status,
        its log, and the log's last line (skog-sim's reason)."""
        d = self.run_dir(run)
        try:
            with open(os.path.join(d, FAILMARK)) as f:
                status = f.read().strip()
        except OSError:
            status = "failed"
        last = ""
        try:
            with open(os.path.join(d, LOG), errors="replace") as f:
                lines = [l.strip() for l in f if l.strip() and not l.startswith("# ")]
            last = lines[-1] if lines else ""
        except OSError:
            pass
        return f"run {run.id} failed ({status}): {os.path.join(d, LOG)}" + (f": {last}" if last else "")

    def execute(self, run):
        """Runs one run here, in the foreground (the parallel and Slurm
        engines' worker: skog-sweep exec)."""
        cmd, log = self.start(run)
        with log:
            try:
                rc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT).returncode
            except OSError as e:
                log.write(f"skog-sweep: cannot start {cmd[0]}: {e.strerror}\n")
                rc = 127
        return self.finish(run, rc)
