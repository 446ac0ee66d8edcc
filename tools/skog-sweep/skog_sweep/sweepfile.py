"""The sweep file: the project's INI-like layout (like machine files).

    skog-sweep 1
    [sweep]              name, results folder
    [base]               one value per key: the run every run starts from
    [factors]            key = a list of values, or FROM to TO step S / count N
    [runs]               or: an explicit table, a header of keys, a row per run

Every error names file, line, section and key (errors.at)."""
import math
import os
import shlex

from . import keys
from .errors import SweepError, at

MAX_FILE = 1 << 20
MAX_LINE = 4096
MAX_VALUES = 100000
SECTIONS = ("sweep", "base", "factors", "runs")
SWEEP_KEYS = ("name", "results")


class Value:
    """One value of a key as the file gives it, normalised, with its line."""

    def __init__(self, text, line):
        self.text = text
        self.line = line


class Sweep:
    def __init__(self, path):
        self.path = path
        self.dir = os.path.dirname(os.path.abspath(path))
        stem = os.path.basename(path)
        if stem.endswith(".sweep"):
            stem = stem[: -len(".sweep")]
        self.name = stem
        self.results = None  # default: NAME.results beside the sweep file
        self.base = {}  # key -> Value
        self.factors = []  # (key, [Value], line), in the file's order
        self.table_keys = None  # [runs]: the header's keys
        self.table_rows = []  # [runs]: [(line, [Value])]

    def resolve(self, key, text):
        """The absolute path of a file value (relative to the sweep file)."""
        if keys.BY_NAME[key].kind != keys.FILE:
            return text
        return os.path.normpath(os.path.join(self.dir, text))

    def line_of(self, key):
        """The line that gives a key: its [base] line, its factor's, or the
        [runs] header's."""
        if key in self.base:
            return self.base[key].line
        for k, _, line in self.factors:
            if k == key:
                return line
        return getattr(self, "table_header_line", 0)

    def varying(self):
        """The keys that differ between runs, in the file's order."""
        if self.table_keys is not None:
            return list(self.table_keys)
        return [k for k, _, _ in self.factors]


def number_text(path, line, section, key, token):
    """A number as the plan writes it: '%.12g', so that 12000, 12e3 and
    12000.0 are one value (and one run id)."""
    try:
        x = float(token)
    except ValueError:
        raise at(path, line, section, key, f"'{token}' is not a number")
    if not math.isfinite(x):
        raise at(path, line, section, key, f"'{token}' is not a finite number")
    k = keys.BY_NAME[key]
    if k.minimum is not None and x < k.minimum:
        raise at(path, line, section, key, f"{token}: must be {k.minimum:g} or more")
    return x, "%.12g" % x


def value_of(sweep, line, section, key, token):
    k = keys.BY_NAME[key]
    path = sweep.path
    if k.kind == keys.NUMBER:
        return Value(number_text(path, line, section, key, token)[1], line)
    if k.kind == keys.FLAG:
        t = token.lower()
        if t in ("yes", "true", "1", "on"):
            return Value("yes", line)
        if t in ("no", "false", "0", "off"):
            return Value("no", line)
        raise at(path, line, section, key, f"'{token}': must be yes or no")
    text = os.path.normpath(token)
    full = sweep.resolve(key, text)
    if not os.path.exists(full):
        raise at(path, line, section, key, f"{token}: no such file ({full})")
    if not os.path.isfile(full):
        raise at(path, line, section, key, f"{token}: not a regular file")
    if not os.access(full, os.R_OK):
        raise at(path, line, section, key, f"{token}: cannot be read")
    return Value(text, line)


def expand_range(sweep, line, key, tokens):
    """FROM to TO step S, or FROM to TO count N: the end is included."""
    path = sweep.path
    if keys.BY_NAME[key].kind != keys.NUMBER:
        raise at(path, line, "factors", key, "a range needs a numeric key")
    if len(tokens) != 5 or tokens[3] not in ("step", "count"):
        raise at(path, line, "factors", key, "a range is 'FROM to TO step S' or 'FROM to TO count N'")
    a = number_text(path, line, "factors", key, tokens[0])[0]
    b = number_text(path, line, "factors", key, tokens[2])[0]
    try:
        s = float(tokens[4])
    except ValueError:
        raise at(path, line, "factors", key, f"'{tokens[4]}' is not a number")
    if tokens[3] == "count":
        if not s.is_integer() or s < 1 or s > MAX_VALUES:
            raise at(path, line, "factors", key, f"count {tokens[4]}: must be a whole number, 1 to {MAX_VALUES}")
        n = int(s)
        xs = [a] if n == 1 else [a + (b - a) * i / (n - 1) for i in range(n)]
    else:
        if not math.isfinite(s) or s <= 0:
            raise at(path, line, "factors", key, f"step {tokens[4]}: must be more than 0")
        if b < a:
            raise at(path, line, "factors", key, f"range {tokens[0]} to {tokens[2]}: TO is below FROM")
        n = math.floor((b - a) / s * (1 + 1e-12) + 1e-9) + 1
        if n > MAX_VALUES:
            raise at(path, line, "factors", key, f"range gives {n} values, more than {MAX_VALUES}")
        xs = [a + i * s for i in range(n)]
    # check each against the key's minimum, and write them as the plan does
    return [Value(number_text(path, line, "factors", key, repr(x))[1], line) for x in xs]


def tokens_of(path, lineno, section, key, text):
    try:
        toks = shlex.split(text, comments=True)
    except ValueError as e:
        raise at(path, lineno, section, key, f"cannot split the value: {e}")
    out = []
    for t in toks:  # commas separate values too, as blanks do
        out.extend(p for p in t.split(",") if p != "")
    return out


def read_lines(path):
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_FILE + 1)
    except FileNotFoundError:
        raise SweepError(f"{path}: no such file")
    except OSError as e:
        raise SweepError(f"{path}: cannot read: {e.strerror}")
    if len(data) > MAX_FILE:
        raise SweepError(f"{path}: larger than {MAX_FILE} bytes: not a sweep file")
    lines = data.split(b"\n")
    out = []
    for i, raw in enumerate(lines, 1):
        if b"\0" in raw:
            raise at(path, i, None, None, "a NUL byte: not a text file")
        if len(raw) > MAX_LINE:
            raise at(path, i, None, None, f"line longer than {MAX_LINE} bytes")
        try:
            out.append(raw.decode("utf-8").rstrip("\r"))
        except UnicodeDecodeError:
            raise at(path, i, None, None, "not UTF-8 text")
    return out


def load(path):
    sweep = Sweep(path)
    lines = read_lines(path)
    section = None
    seen = {s: {} for s in SECTIONS}  # section -> key -> line
    section_line = {}
    header_done = False
    for lineno, text in enumerate(lines, 1):
        stripped = text.strip()
        if stripped == "" or stripped.startswith("#"):
            continue
        if not header_done:
            if stripped.split("#")[0].split() != ["skog-sweep", "1"]:
                raise at(path, lineno, None, None, "not a sweep file: the first line must be 'skog-sweep 1'")
            header_done = True
            continue
        if stripped.startswith("["):
            name = stripped.split("#")[0].strip()
            if not name.endswith("]"):
                raise at(path, lineno, None, None, f"'{name}': a section is [NAME]")
            name = name[1:-1].strip()
            if name not in SECTIONS:
                raise at(path, lineno, None, None, f"[{name}]: unknown section (expected {', '.join(SECTIONS)})")
            if name in section_line:
                raise at(path, lineno, None, None, f"[{name}]: second time (first at line {section_line[name]})")
            if name in ("factors", "runs") and ({"factors", "runs"} & set(section_line)):
                other = "runs" if name == "factors" else "factors"
                raise at(path, lineno, None, None, f"[{name}] and [{other}] exclude each other")
            section_line[name] = lineno
            section = name
            continue
        if section is None:
            raise at(path, lineno, None, None, "a line before the first [section]")
        if section == "runs":
            parse_runs_line(sweep, lineno, text)
            continue
        if section == "factors" and text[0] in " \t" and "=" not in text.split("#")[0] and sweep.factors:
            continue_factor(sweep, lineno, text)  # a list goes on on indented lines
            continue
        if "=" not in text:
            raise at(path, lineno, section, None, f"'{stripped}': expected KEY = VALUE")
        key, rest = text.split("=", 1)
        key = key.strip()
        if key in seen[section]:
            raise at(path, lineno, section, key, f"second time in the section (first at line {seen[section][key]})")
        seen[section][key] = lineno
        if section == "sweep":
            parse_sweep_key(sweep, lineno, key, rest)
            continue
        if key not in keys.BY_NAME:
            raise at(path, lineno, section, key, f"unknown key (expected {', '.join(k.name for k in keys.KEYS)})")
        toks = tokens_of(path, lineno, section, key, rest)
        if section == "base":
            if len(toks) != 1:
                raise at(path, lineno, section, key, "needs one value" if not toks else
                         f"{len(toks)} values: a base key takes one (a list belongs in [factors])")
            sweep.base[key] = value_of(sweep, lineno, section, key, toks[0])
        else:
            if not toks:
                raise at(path, lineno, section, key, "empty factor: no values")
            if len(toks) >= 2 and toks[1] == "to":
                vals = expand_range(sweep, lineno, key, toks)
            else:
                vals = [value_of(sweep, lineno, section, key, t) for t in toks]
            check_twice(sweep, lineno, key, vals)
            sweep.factors.append((key, vals, lineno))
    if not header_done:
        raise SweepError(f"{path}: empty: not a sweep file (the first line must be 'skog-sweep 1')")
    if sweep.table_keys is not None and not sweep.table_rows:
        raise at(path, section_line["runs"], "runs", None, "empty table: a header and no runs")
    check_keys(sweep, seen, section_line)
    if sweep.results is None:
        sweep.results = os.path.join(sweep.dir, sweep.name + ".results")
    return sweep


def check_twice(sweep, lineno, key, vals):
    texts = [v.text for v in vals]
    for v in vals:
        if texts.count(v.text) > 1:
            raise at(sweep.path, lineno, "factors", key, f"value {v.text} twice")


def continue_factor(sweep, lineno, text):
    key, vals, first = sweep.factors[-1]
    toks = tokens_of(sweep.path, lineno, "factors", key, text)
    if toks and len(toks) >= 2 and toks[1] == "to":
        raise at(sweep.path, lineno, "factors", key, "a range goes on the key's own line")
    vals.extend(value_of(sweep, lineno, "factors", key, t) for t in toks)
    check_twice(sweep, lineno, key, vals)


def parse_sweep_key(sweep, lineno, key, rest):
    if key not in SWEEP_KEYS:
        raise at(sweep.path, lineno, "sweep", key, f"unknown key (expected {', '.join(SWEEP_KEYS)})")
    toks = tokens_of(sweep.path, lineno, "sweep", key, rest)
    if len(toks) != 1:
        raise at(sweep.path, lineno, "sweep", key, "needs one value")
    if key == "name":
        t = toks[0]
        if not all(c.isalnum() or c in "_-." for c in t) or t.startswith("."):
            raise at(sweep.path, lineno, "sweep", key, f"'{t}': letters, digits, '_', '-' and '.' only")
        sweep.name = t
    else:
        sweep.results = os.path.normpath(os.path.join(sweep.dir, toks[0]))


def parse_runs_line(sweep, lineno, text):
    path = sweep.path
    toks = tokens_of(path, lineno, "runs", None, text)
    if not toks:
        return
    if sweep.table_keys is None:
        for i, k in enumerate(toks):
            if k not in keys.BY_NAME:
                raise at(path, lineno, "runs", k, f"unknown key (expected {', '.join(x.name for x in keys.KEYS)})")
            if k in toks[:i]:
                raise at(path, lineno, "runs", k, "twice in the header")
        sweep.table_keys = toks
        sweep.table_header_line = lineno
        return
    if len(toks) != len(sweep.table_keys):
        raise at(path, lineno, "runs", None,
                 f"{len(toks)} values for the header's {len(sweep.table_keys)} keys")
    sweep.table_rows.append((lineno, [value_of(sweep, lineno, "runs", k, t) for k, t in zip(sweep.table_keys, toks)]))


def check_keys(sweep, seen, section_line):
    path = sweep.path
    varying = {}
    for k, _, line in sweep.factors:
        varying[k] = line
    if sweep.table_keys is not None:
        for k in sweep.table_keys:
            varying[k] = sweep.table_header_line
    for k, line in varying.items():
        if k in sweep.base:
            raise at(path, line, "factors" if sweep.table_keys is None else "runs", k,
                     f"also in [base] (line {sweep.base[k].line}): give it in one place")
    for k in keys.REQUIRED:
        if k not in sweep.base and k not in varying:
            raise SweepError(f"{path}: {k}: required, in [base] or as a factor")
    both = [k for k in ("distance", "time") if k in sweep.base or k in varying]
    if len(both) == 2:
        line = sweep.base["time"].line if "time" in sweep.base else varying["time"]
        raise at(path, line, None, "time", "distance and time exclude each other")
