"""The GNU parallel engine: `parallel` runs `skog-sweep exec` once per run,
on this machine or, with --sshloginfile, on several (which must see the
same paths: the sweep, its inputs and the results folder on a shared file
system, skog-sweep and skog-sim installed at the same place)."""
import os
import shlex
import subprocess
import sys

from .errors import SweepError
from .outputs import write_atomic


def gnu_parallel():
    try:
        out = subprocess.run(["parallel", "--version"], capture_output=True, text=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        raise SweepError("parallel: GNU parallel not found (Debian: apt-get install parallel)")
    if "GNU parallel" not in out:
        raise SweepError("parallel: not GNU parallel (moreutils' parallel is another program)")
    return "parallel"


def worker_command(ws):
    """The command line every engine's worker runs: skog-sweep exec."""
    launcher = os.path.realpath(sys.argv[0])
    return [launcher, "exec", os.path.abspath(ws.sweep.path), "--results", ws.results,
            "--skog-sim", ws.skog_sim, "--quiet"]


def run_parallel(ws, todo, jobs, sshloginfile=None):
    exe = gnu_parallel()
    d = os.path.join(ws.results, "parallel")
    ids = os.path.join(d, "ids.txt")
    write_atomic(ids, "".join(r.id + "\n" for r in todo))
    cmd = [exe, "--will-cite", "--halt", "never", "--joblog", os.path.join(d, "joblog"), "-a", ids]
    if sshloginfile:
        if not os.path.isfile(sshloginfile):
            raise SweepError(f"{sshloginfile}: no such file")
        cmd += ["--sshloginfile", os.path.abspath(sshloginfile)]
        if jobs:
            cmd += ["--jobs", str(jobs)]
    else:
        cmd += ["--jobs", str(jobs or 1)]
    if sys.stderr.isatty():
        cmd.append("--bar")
    cmd.append(shlex.join(worker_command(ws)) + " {}")
    try:
        rc = subprocess.run(cmd).returncode
    except OSError as e:
        raise SweepError(f"{exe}: cannot start: {e.strerror}")
    if rc < 0 or rc > 101:  # parallel's own failure, not a count of failed runs
        raise SweepError(f"parallel failed (exit {rc})")
