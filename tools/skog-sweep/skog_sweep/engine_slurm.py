"""The Slurm engine: an sbatch job-array script, one array task per chunk
of runs (one run by default), each task running `skog-sweep exec` on its
runs. With --submit, sbatch submits it and skog-sweep follows the job with
squeue (and, after it, sacct where the cluster keeps accounting) until it
ends, drawing the progress from the runs' stamps in the results folder
(which must be on a file system the nodes share)."""
import hashlib
import os
import shlex
import subprocess
import time

from .engine_parallel import worker_command
from .errors import SweepError
from .execute import COMPLETE, FAILED
from .outputs import write_atomic


def write_script(ws, todo, chunk=1, jobs=0, sbatch_options=()):
    tasks = [todo[i:i + chunk] for i in range(0, len(todo), chunk)]
    listing = "".join(" ".join(r.id for r in t) + "\n" for t in tasks)
    tag = hashlib.sha256(listing.encode()).hexdigest()[:8]
    d = os.path.join(ws.results, "slurm")
    # the tasks file is named by its content, so that writing the script
    # again for other runs never changes what a queued job reads
    tasks_file = os.path.join(d, f"{ws.sweep.name}-{tag}.tasks")
    script = os.path.join(d, f"{ws.sweep.name}.sbatch")
    write_atomic(tasks_file, listing)
    array = f"0-{len(tasks) - 1}" + (f"%{jobs}" if jobs else "")
    lines = [
        "#!/bin/sh",
        f"# skog-sweep {ws.sweep.name}: {len(todo)} runs in {len(tasks)} array tasks of up to {chunk}",
        f"# (written by skog-sweep run --engine slurm; submit with: sbatch {script})",
        f"#SBATCH --job-name=skog-sweep-{ws.sweep.name}",
        f"#SBATCH --array={array}",
        "#SBATCH --ntasks=1",
        "#SBATCH --cpus-per-task=1",
        f"#SBATCH --output={d}/task-%A_%a.out",
    ]
    lines += [f"#SBATCH {o}" for o in sbatch_options]
    lines += [
        "set -eu",
        f'ids=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" {shlex.quote(tasks_file)})',
        "# shellcheck disable=SC2086",
        "exec " + shlex.join(worker_command(ws)) + " $ids",
        "",
    ]
    write_atomic(script, "\n".join(lines))
    os.chmod(script, 0o755)
    return script, len(tasks)


def slurm_command(name, *args):
    try:
        return subprocess.run([name, *args], capture_output=True, text=True, timeout=120)
    except FileNotFoundError:
        raise SweepError(f"{name}: not found: is this a Slurm login node?")
    except subprocess.TimeoutExpired:
        raise SweepError(f"{name}: no answer in 120 s")


def submit(script):
    p = slurm_command("sbatch", "--parsable", script)
    if p.returncode != 0:
        msg = (p.stderr.strip().splitlines() or ["no message"])[-1]
        raise SweepError(f"sbatch {script}: {msg}")
    return p.stdout.strip().split(";")[0]


def job_states(job):
    """The states of the job's array tasks squeue still lists (empty when
    the job has left the queue)."""
    p = slurm_command("squeue", "-h", "-r", "-j", job, "-o", "%T")
    if p.returncode != 0:
        if "Invalid job id" in p.stderr:
            return []
        raise SweepError(f"squeue -j {job}: {(p.stderr.strip().splitlines() or ['failed'])[-1]}")
    return [s for s in p.stdout.split() if s]


def accounting(job):
    """sacct's count of the job's tasks by state, or None without accounting."""
    try:
        p = subprocess.run(["sacct", "-n", "-X", "-P", "-j", job, "-o", "State"],
                           capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        return None
    if p.returncode != 0 or not p.stdout.strip():
        return None
    count = {}
    for s in p.stdout.split():
        count[s] = count.get(s, 0) + 1
    return count


def follow(ws, job, todo, progress, timeout=None, poll=1.0):
    t0 = time.monotonic()
    while True:
        states = job_states(job)
        st = [ws.state(r) for r in todo]
        queued = {s: states.count(s) for s in set(states)}
        extra = "".join(f", {n} {s.lower()}" for s, n in sorted(queued.items()))
        progress.set(st.count(COMPLETE), st.count(FAILED), f" (job {job}{extra})")
        if not states:
            break
        if timeout is not None and time.monotonic() - t0 > timeout:
            progress.close()
            raise SweepError(f"job {job} still in the queue after {timeout:g} s; "
                             f"follow it with: skog-sweep status {ws.sweep.path}")
        time.sleep(poll)
    progress.close()
    return accounting(job)
