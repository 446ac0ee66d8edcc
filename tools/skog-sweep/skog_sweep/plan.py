"""The run table: the factorial of the factors (the last varies fastest)
or the explicit [runs] table, each run on top of the base, and each run's
id, a hash of its parameters, so that the same run has the same id in
every plan, whatever the order of the file's lines or of the factors."""
import hashlib
import itertools

from . import keys
from .errors import SweepError, at


class Run:
    def __init__(self, params, line):
        self.params = params  # key -> normalised text, every key given
        self.line = line  # the line of the last value that made it
        self.id = run_id(params)


def run_id(params):
    canon = "".join(f"{k}={params[k]}\n" for k in sorted(params))
    return hashlib.sha256(canon.encode()).hexdigest()[:12]


def expand(sweep):
    base = {k: v.text for k, v in sweep.base.items()}
    runs = []
    if sweep.table_keys is not None:
        for line, row in sweep.table_rows:
            p = dict(base)
            p.update({k: v.text for k, v in zip(sweep.table_keys, row)})
            runs.append(Run(p, line))
    elif sweep.factors:
        names = [k for k, _, _ in sweep.factors]
        for combo in itertools.product(*[vals for _, vals, _ in sweep.factors]):
            p = dict(base)
            p.update({k: v.text for k, v in zip(names, combo)})
            runs.append(Run(p, max(v.line for v in combo)))
    else:
        runs.append(Run(base, 0))
    seen = {}
    for r in runs:
        if r.id in seen:
            raise at(sweep.path, r.line, "runs", None, f"the same run as line {seen[r.id]}")
        seen[r.id] = r.line
    return runs


def columns(sweep):
    """The parameter columns of the plan and the table: the varying keys
    first, then the base's, in the keys table's order."""
    vary = sweep.varying()
    rest = [k.name for k in keys.KEYS if k.name in sweep.base and k.name not in vary]
    return vary + rest


def select(runs, ids):
    """The runs named by id (or a unique prefix of one), in plan order."""
    out = []
    for want in ids:
        hit = [r for r in runs if r.id.startswith(want)]
        if not hit:
            raise SweepError(f"{want}: no run of the sweep has this id (see skog-sweep plan)")
        if len(hit) > 1:
            raise SweepError(f"{want}: ambiguous: the id of {len(hit)} runs")
        if hit[0] not in out:
            out.append(hit[0])
    return sorted(out, key=runs.index)
