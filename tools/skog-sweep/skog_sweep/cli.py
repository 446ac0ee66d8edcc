"""The command line: plan, run, status, collect, and exec (the worker the
parallel and Slurm engines start). Every failure is one line on standard
error starting 'skog-sweep: '; exit 1 for a bad input or a failed run, 2
for a bad command line."""
import argparse
import os
import sys

from . import collect as collect_mod
from . import plan as plan_mod
from . import sweepfile
from .engine_local import Stopped, run_local
from .engine_parallel import run_parallel
from .engine_slurm import follow, submit, write_script
from .errors import SweepError, UsageError
from .execute import COMPLETE, FAILED, STALE, Workspace
from .plot import plot
from .progress import Progress


class Parser(argparse.ArgumentParser):
    def error(self, message):
        raise UsageError(f"{message} (see skog-sweep --help)")


def positive(text):
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number")
    if n < 1:
        raise argparse.ArgumentTypeError(f"{n}: must be 1 or more")
    return n


def seconds(text):
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number")
    if not x > 0:
        raise argparse.ArgumentTypeError(f"{text}: must be more than 0")
    return x


def parser():
    p = Parser(prog="skog-sweep", description="Studies of many skog-sim runs: plan them, run them on "
               "this machine, with GNU parallel or on Slurm, and collect their summaries into one "
               "table and plots. Manual: docs/skog-sweep.md.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True

    def common(sp):
        sp.add_argument("sweep", metavar="SWEEP", help="the sweep file")
        sp.add_argument("--results", metavar="DIR", help="the results folder (default: the sweep file's)")
        sp.add_argument("--skog-sim", metavar="PATH", help="skog-sim (default: beside skog-sweep, $SKOG_SIM, PATH)")

    sp = sub.add_parser("plan", help="print the run table: one line per run, its id first")
    common(sp)
    sp.add_argument("--all", action="store_true", help="every parameter, not only the varying ones")

    sp = sub.add_parser("run", help="run what is not complete")
    common(sp)
    sp.add_argument("--engine", choices=("local", "parallel", "slurm"), default="local")
    sp.add_argument("--jobs", type=positive, metavar="N",
                    help="runs at once (local, parallel: default the CPU count; slurm: the array's limit)")
    sp.add_argument("--only", action="append", metavar="ID", default=[],
                    help="only these runs (an id or a unique prefix; repeatable, or comma separated)")
    sp.add_argument("--sshloginfile", metavar="FILE", help="parallel: hosts to run on (GNU parallel's)")
    sp.add_argument("--chunk", type=positive, default=1, metavar="N", help="slurm: runs per array task (default 1)")
    sp.add_argument("--sbatch", action="append", default=[], metavar="OPTION",
                    help="slurm: an extra '#SBATCH OPTION' line, e.g. --sbatch=--partition=short")
    sp.add_argument("--submit", action="store_true", help="slurm: submit the script and follow the job")
    sp.add_argument("--timeout", type=seconds, metavar="S", help="slurm --submit: stop following after S seconds")
    sp.add_argument("--poll", type=seconds, default=2.0, metavar="S", help="slurm --submit: seconds between squeue calls")

    sp = sub.add_parser("status", help="each run's state: complete, failed, stale or missing")
    common(sp)

    sp = sub.add_parser("collect", help="the table of all runs, and plots")
    common(sp)
    sp.add_argument("-o", "--output", metavar="FILE", help="the table (default: RESULTS/table.tsv)")
    sp.add_argument("--no-timing", action="store_true", help="leave out the timing columns (the only ones "
                    "that differ between two runs of the same sweep)")
    sp.add_argument("--show", metavar="COLUMNS", help="print these columns (comma separated), aligned")
    sp.add_argument("--plot", action="append", default=[], metavar="FIGURE", help="a PNG of FIGURE against --against")
    sp.add_argument("--against", metavar="FACTOR", help="the factor on the plots' x axis")
    sp.add_argument("--plot-dir", metavar="DIR", help="where the PNGs go (default: RESULTS/plots)")

    sp = sub.add_parser("exec", help="run the given runs here, one after another (the engines' worker)")
    common(sp)
    sp.add_argument("ids", nargs="+", metavar="ID")
    sp.add_argument("--quiet", action="store_true", help="no line per run")
    return p


def load(args):
    sweep = sweepfile.load(args.sweep)
    runs = plan_mod.expand(sweep)
    return Workspace(sweep, args.results, args.skog_sim), runs


def cmd_plan(args):
    ws, runs = load(args)
    cols = plan_mod.columns(ws.sweep) if args.all else ws.sweep.varying()
    rows = [["id"] + cols] + [[r.id] + [r.params.get(k, "-") for k in cols] for r in runs]
    sys.stdout.write(collect_mod.align(rows))
    return 0


def report(ws, runs, ran):
    """The end of a run: every failed run with its log, and the counts."""
    states = [ws.state(r) for r in runs]
    for r, s in zip(runs, states):
        if s == FAILED:
            print(f"skog-sweep: {ws.failure_line(r)}", file=sys.stderr)
    others = [r.id for r, s in zip(runs, states) if s not in (COMPLETE, FAILED)]
    if others:
        print(f"skog-sweep: {len(others)} runs did not finish: {' '.join(others)}", file=sys.stderr)
    print(f"skog-sweep: ran {ran}: {states.count(COMPLETE)} of {len(runs)} runs complete, "
          f"{states.count(FAILED)} failed, {len(others)} not run")
    return 0 if states.count(COMPLETE) == len(runs) else 1


def cmd_run(args):
    ws, runs = load(args)
    if args.only:
        runs = plan_mod.select(runs, [i for o in args.only for i in o.split(",") if i])
    ws.check_tool(runs)
    states = [ws.state(r) for r in runs]
    todo = [r for r, s in zip(runs, states) if s != COMPLETE]
    stale = states.count(STALE)
    if args.sshloginfile and args.engine != "parallel":
        raise UsageError("--sshloginfile is for --engine parallel")
    if (args.submit or args.chunk != 1 or args.sbatch) and args.engine != "slurm":
        raise UsageError("--submit, --chunk and --sbatch are for --engine slurm")
    for o in args.sbatch:
        if "\n" in o or "\r" in o:
            raise UsageError("--sbatch: an option on one line")
    if args.engine == "slurm" or (args.engine == "parallel" and args.sshloginfile):
        jobs = args.jobs or 0  # the array's limit; the sshloginfile's N/host
    else:
        jobs = args.jobs or os.cpu_count() or 1
    how = args.engine + (f", {jobs} at once" if jobs else
                         f", the hosts of {args.sshloginfile}" if args.sshloginfile else "")
    print(f"skog-sweep: {len(runs)} runs: {len(runs) - len(todo)} complete (skipped), {len(todo)} to run"
          + (f" ({stale} with changed inputs)" if stale else "") + f" ({how})", flush=True)
    if not todo:
        return report(ws, runs, 0)
    if args.engine == "local":
        try:
            run_local(ws, todo, jobs)
        except Stopped as e:
            report(ws, runs, len(todo))
            print(f"skog-sweep: stopped by signal {e.signum}; run the sweep again to finish it", file=sys.stderr)
            return 128 + e.signum
    elif args.engine == "parallel":
        run_parallel(ws, todo, jobs, args.sshloginfile)
    else:
        script, ntasks = write_script(ws, todo, args.chunk, args.jobs or 0, args.sbatch)
        if not args.submit:
            print(f"skog-sweep: wrote {script}: {len(todo)} runs in {ntasks} array tasks; "
                  f"submit it with: sbatch {script}")
            return 0
        job = submit(script)
        print(f"skog-sweep: submitted job {job}: {ntasks} array tasks", flush=True)
        acct = follow(ws, job, todo, Progress(len(todo), f"slurm {job}"), args.timeout, args.poll)
        if acct:
            print("skog-sweep: sacct: " + ", ".join(f"{n} {s}" for s, n in sorted(acct.items())))
    return report(ws, runs, len(todo))


def cmd_status(args):
    ws, runs = load(args)
    cols = ws.sweep.varying()
    counts = {}
    rows = [["id", "state"] + cols]
    for r in runs:
        s = ws.state(r)
        counts[s] = counts.get(s, 0) + 1
        rows.append([r.id, s] + [r.params.get(k, "-") for k in cols])
    sys.stdout.write(collect_mod.align(rows))
    for r in runs:
        if ws.state(r) == FAILED:
            print(f"skog-sweep: {ws.failure_line(r)}", file=sys.stderr)
    print(f"skog-sweep: {len(runs)} runs: " + ", ".join(f"{n} {s}" for s, n in sorted(counts.items())))
    return 0 if counts.get(COMPLETE, 0) == len(runs) else 1


def cmd_collect(args):
    ws, runs = load(args)
    if args.plot and not args.against:
        raise UsageError("--plot needs --against FACTOR")
    header, table = collect_mod.gather(ws, runs, timing=not args.no_timing)
    out = args.output or os.path.join(ws.results, "table.tsv")
    show = [c for c in args.show.split(",") if c] if args.show else []
    for c in show:
        if c not in header:
            raise UsageError(f"--show {c}: not a column of the table ({', '.join(header[:8])}, ...)")
    plots = []
    for fig in args.plot:
        d = args.plot_dir or os.path.join(ws.results, "plots")
        plots.append((fig, os.path.join(d, f"{fig}-vs-{args.against}.png")))
    for fig, path in plots:  # check them all before writing anything
        if fig not in header[2:]:
            raise UsageError(f"--plot {fig}: not a column of the table")
    collect_mod.write(out, header, table)
    for fig, path in plots:
        plot(header, table, fig, args.against, ws.sweep.varying(), path)
    complete = sum(1 for r in table if r[1] == COMPLETE)
    if show:
        sys.stdout.write(collect_mod.aligned(header, table, show))
    print(f"skog-sweep: {out}: {len(table)} runs, {complete} complete" +
          "".join(f"; {p}" for _, p in plots), file=sys.stderr if show else sys.stdout)
    if complete < len(table):
        print(f"skog-sweep: {len(table) - complete} of {len(table)} runs are not complete "
              f"(skog-sweep status {args.sweep})", file=sys.stderr)
    return 0


def cmd_exec(args):
    ws, runs = load(args)
    mine = plan_mod.select(runs, args.ids)
    ws.check_tool(mine)
    bad = 0
    for r in mine:
        if ws.state(r) == COMPLETE:
            continue
        ok = ws.execute(r)
        if not ok:
            bad += 1
            print(f"skog-sweep: {ws.failure_line(r)}", file=sys.stderr)
        elif not args.quiet:
            print(f"skog-sweep: run {r.id} complete")
    return 1 if bad else 0


def main(argv=None):
    try:
        args = parser().parse_args(argv)
        return {"plan": cmd_plan, "run": cmd_run, "status": cmd_status,
                "collect": cmd_collect, "exec": cmd_exec}[args.command](args)
    except UsageError as e:
        print(f"skog-sweep: {e}", file=sys.stderr)
        return 2
    except SweepError as e:
        print(f"skog-sweep: {e}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        return 1
    except OSError as e:
        print(f"skog-sweep: {e.filename or ''}: {e.strerror}", file=sys.stderr)
        return 1
