#!/bin/sh
# skog-sweep plan (docs/skog-sweep.md): factorial counts, ranges, an
# explicit run table, run ids that depend on the parameters only (not on
# the order of the file's lines), and bad sweep files refused with one
# line naming file and line; and thousands of damaged sweep files, each
# read or refused with such a line, never a Python traceback.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
sw=$b/bin/skog-sweep
cli_tool=skog-sweep
. "$top/tests/sh/cli_lib.sh"

cp "$top/machines/valmet840.machine" "$tmp/m.machine"
cp "$top/tyres/forestry_600_55_26.5_100kPa.tir" "$tmp/t100.tir"
cp "$top/tyres/forestry_600_55_26.5_300kPa.tir" "$tmp/t300.tir"
: >"$tmp/t.grid"
cat >"$tmp/a.sweep" <<'S'
skog-sweep 1
# a 2 x 3 x 4 factorial
[base]
machine = m.machine
track = t.grid
distance = 1
[factors]
tyre = t100.tir t300.tir
payload = 0 to 12000 step 6000
speed = 0.5, 0.75, 1, 1.25
S
expect 0 "$sw" plan "$tmp/a.sweep"
[ "$(wc -l <"$tmp/out")" -eq 25 ] || fail "2 x 3 x 4 factorial: $(($(wc -l <"$tmp/out") - 1)) runs, expected 24"
head -n 1 "$tmp/out" | grep -q '^id  *tyre  *payload  *speed$' || fail "plan header: $(head -n 1 "$tmp/out")"
# the last factor varies fastest; numbers as %.12g
sed -n 2p "$tmp/out" | grep -q ' t100.tir  *0  *0.5$' || fail "first run: $(sed -n 2p "$tmp/out")"
sed -n 25p "$tmp/out" | grep -q ' t300.tir  *12000  *1.25$' || fail "last run: $(sed -n 25p "$tmp/out")"
awk 'NR > 1 { print $1 }' "$tmp/out" | sort -u | wc -l | grep -qx 24 || fail "ids are not unique"
[ -z "$(awk 'NR > 1 { print $1 }' "$tmp/out" | grep -Ev '^[0-9a-f]{12}$')" ] || fail "ids are not 12 hex digits"
awk 'NR > 1 { print $1, $2, $3, $4 }' "$tmp/out" | sort >"$tmp/ids-a"

# stable: the same runs from a file in another order, with other spellings
# of the same numbers, give the same ids; a count range is the same range
cat >"$tmp/b.sweep" <<'S'
skog-sweep 1
[factors]
speed = 1.25 1.0 0.75 0.50
payload = 0 to 12e3 count 3
tyre = ./t300.tir t100.tir
[base]
distance = 1.0
track = t.grid
machine = m.machine
S
expect 0 "$sw" plan "$tmp/b.sweep"
awk 'NR == 1 { for (i = 2; i <= NF; i++) c[$i] = i; next }
     { print $1, $(c["tyre"]), $(c["payload"]), $(c["speed"]) }' "$tmp/out" | sort >"$tmp/ids-b"
cmp -s "$tmp/ids-a" "$tmp/ids-b" || { diff "$tmp/ids-a" "$tmp/ids-b" | head; fail "the same runs have other ids"; }
# a list continued on indented lines is the same list
sed 's/^tyre = t100.tir t300.tir$/tyre = t100.tir\n       t300.tir   # continued/' "$tmp/a.sweep" >"$tmp/a2.sweep"
grep -q '^       t300.tir' "$tmp/a2.sweep" || fail "test set-up: no continued line"
"$sw" plan "$tmp/a.sweep" >"$tmp/plan-a"
expect 0 "$sw" plan "$tmp/a2.sweep"
cmp -s "$tmp/plan-a" "$tmp/out" || fail "a continued list gives another plan"
# a change of the base changes every id; a value added to a factor keeps the others' ids
sed 's/^distance = 1$/distance = 2/' "$tmp/a.sweep" >"$tmp/c.sweep"
"$sw" plan "$tmp/c.sweep" | awk 'NR > 1 { print $1 }' | sort >"$tmp/ids-c"
[ -z "$(awk '{ print $1 }' "$tmp/ids-a" | sort | comm -12 - "$tmp/ids-c")" ] || fail "a changed base kept an id"
sed 's/^speed = .*/speed = 0.5, 0.75, 1, 1.25, 1.5/' "$tmp/a.sweep" >"$tmp/d.sweep"
"$sw" plan "$tmp/d.sweep" | awk 'NR > 1 { print $1 }' | sort >"$tmp/ids-d"
[ "$(wc -l <"$tmp/ids-d")" -eq 30 ] || fail "2 x 3 x 5 is not 30 runs"
[ "$(awk '{ print $1 }' "$tmp/ids-a" | sort | comm -12 - "$tmp/ids-d" | wc -l)" -eq 24 ] ||
  fail "adding a value changed the ids of the runs that were there"

# an explicit run table; no factors: one run of the base
cat >"$tmp/e.sweep" <<'S'
skog-sweep 1
[base]
machine = m.machine
track = t.grid
distance = 1
[runs]
tyre      payload   speed   # a comment
t100.tir  0         1
t300.tir  12000     0.5
t100.tir  12000     1
S
expect 0 "$sw" plan "$tmp/e.sweep"
[ "$(wc -l <"$tmp/out")" -eq 4 ] || fail "a run table of 3: $(cat "$tmp/out")"
grep -q "$(awk '$2 == "t300.tir" && $3 == 12000 && $4 == 0.5 { print $1 }' "$tmp/ids-a")  *t300.tir  *12000  *0.5" "$tmp/out" ||
  fail "a table run has another id than the same factorial run"
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n' >"$tmp/f.sweep"
expect 0 "$sw" plan "$tmp/f.sweep" --all
[ "$(wc -l <"$tmp/out")" -eq 2 ] || fail "no factors: not one run"
grep -q '^id  *machine  *track$' "$tmp/out" || fail "plan --all header: $(head -n 1 "$tmp/out")"

# bad sweep files: one line, naming file:line: [section]: key. The first
# two through the installed launcher; the rest are queued and given to
# skog-sweep's own main() in one Python (the same code, the same messages
# and exit status, without a Python start each).
bad_cli() { # LINE PATTERN: the sweep from stdin is refused at LINE with PATTERN
  cat >"$tmp/bad.sweep"
  expect 1 "$sw" plan "$tmp/bad.sweep"
  grep -q "^skog-sweep: $tmp/bad.sweep:$1: $2" "$tmp/err" || fail "expected bad.sweep:$1: $2, got: $(cat "$tmp/err")"
}
bad() { # LINE PATTERN: queued; checked by check_bad below (the function
  # runs in the pipeline's subshell: the count is the queue's length)
  nbad=$(($(cat "$tmp/bad.cases" 2>/dev/null | wc -l) + 1))
  cat >"$tmp/bad$nbad.sweep"
  printf '%s\t%s\t%s\n' "$tmp/bad$nbad.sweep" "$1" "$2" >>"$tmp/bad.cases"
}
check_bad() {
  PYTHONDONTWRITEBYTECODE=1 python3 - "$b/lib/skog-sweep" "$tmp/bad.cases" <<'PY'
import contextlib, io, re, sys
sys.path.insert(0, sys.argv[1])
from skog_sweep.cli import main
n = 0
for case in open(sys.argv[2]).read().splitlines():
    path, line, pattern = case.split("\t")
    err, out = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        rc = main(["plan", path])
    msg = err.getvalue()
    # the pattern is grep's (basic): its parentheses are literal
    want = "skog-sweep: " + re.escape(path) + ":" + line + ": " + re.sub(r"(?<!\\)([()])", r"\\\1", pattern)
    ok = rc == 1 and out.getvalue() == "" and msg.count("\n") == 1 and re.match(want, msg)
    if not ok:
        sys.exit(f"FAIL: {path}: expected exit 1 and one line {want!r}; got exit {rc}: {msg!r}")
    n += 1
if n < 15:
    sys.exit(f"FAIL: only {n} bad sweep files queued")
print(f"bad sweep files: {n} refused with file and line")
PY
}
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\ncolour = red\n' |
  bad_cli 5 '\[base\]: colour: unknown key'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\n\ntrack = none.grid\n' |
  bad_cli 5 '\[base\]: track: none.grid: no such file'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[factors]\npayload =\n' |
  bad 6 '\[factors\]: payload: empty factor'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[factors]\npayload = # none\n' |
  bad 6 '\[factors\]: payload: empty factor'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[factors]\ntyre = t100.tir t200.tir\n' |
  bad 6 '\[factors\]: tyre: t200.tir: no such file'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[factors]\nspeed = 1 to 0.5 step 0.1\n' |
  bad 6 '\[factors\]: speed: range 1 to 0.5: TO is below FROM'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[factors]\nspeed = 0.5 to 1 step 0\n' |
  bad 6 '\[factors\]: speed: step 0: must be more than 0'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[factors]\nspeed = 1 fast\n' |
  bad 6 "\[factors\]: speed: 'fast' is not a number"
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[factors]\npayload = 0 0\n' |
  bad 6 '\[factors\]: payload: value 0 twice'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\npayload = 1\n[factors]\npayload = 0 1000\n' |
  bad 7 '\[factors\]: payload: also in \[base\] (line 5)'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\npayload = 0 1000\n' |
  bad 5 '\[base\]: payload: 2 values'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[runs]\ntyre payload\nt100.tir\n' |
  bad 7 '\[runs\]: 1 values for the header'"'"'s 2 keys'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[runs]\ntyre mass\n' |
  bad 6 '\[runs\]: mass: unknown key'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[runs]\npayload\n1\n1.0\n' |
  bad 8 '\[runs\]: the same run as line 7'
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\n[factors]\n[runs]\n' |
  bad 6 '\[runs\] and \[factors\] exclude each other'
printf 'skog-sweep 1\n[bases]\n' | bad 2 '\[bases\]: unknown section'
printf 'skog-sweep 2\n' | bad 1 "not a sweep file"
printf 'skog-sweep 1\n[base]\nmachine = "m.machine\n' | bad 3 '\[base\]: machine: cannot split the value'
printf 'skog-sweep 1\n[sweep]\nname = a/b\n' | bad 3 "\[sweep\]: name: 'a/b'"
printf 'skog-sweep 1\n[base]\nmachine = m.machine\ntrack = t.grid\nfollow_line = maybe\n' |
  bad 5 "\[base\]: follow_line: 'maybe': must be yes or no"
check_bad
printf 'skog-sweep 1\n[base]\nmachine = m.machine\n' >"$tmp/bad.sweep"
expect 1 "$sw" plan "$tmp/bad.sweep"
grep -q "bad.sweep: track: required" "$tmp/err" || fail "a missing track: $(cat "$tmp/err")"
expect 1 "$sw" plan "$tmp/none.sweep"
grep -q "none.sweep: no such file" "$tmp/err" || fail "a missing sweep file: $(cat "$tmp/err")"
expect 2 "$sw" plan
expect 2 "$sw" frobnicate "$tmp/a.sweep"
expect 2 "$sw" run "$tmp/a.sweep" --engine cloud
expect 2 "$sw" run "$tmp/a.sweep" --jobs 0

# damaged files: every one read or refused with one line, never a traceback
PYTHONDONTWRITEBYTECODE=1 python3 - "$b/lib/skog-sweep" "$tmp" <<'PY'
import os, random, sys
sys.path.insert(0, sys.argv[1])
from skog_sweep import sweepfile, plan
from skog_sweep.errors import SweepError
tmp = sys.argv[2]
seeds = [open(os.path.join(tmp, n), "rb").read() for n in ("a.sweep", "b.sweep", "e.sweep")]
rng = random.Random(15)
pieces = [b"[", b"]", b"=", b"#", b'"', b"'", b",", b" to ", b" step ", b" count ", b"\n", b"\0", b"\xff",
          b"1e400", b"nan", b"-1", b"[runs]\n", b"[factors]\n", b"payload", b"tyre = t100.tir"]
refused = read = 0
for i in range(3000):
    data = bytearray(rng.choice(seeds))
    for _ in range(rng.randint(1, 4)):
        at = rng.randrange(len(data) + 1)
        op = rng.randrange(3)
        if op == 0:
            data[at:at] = rng.choice(pieces)
        elif op == 1:
            del data[at:at + rng.randint(1, 8)]
        else:
            data[at:at + 1] = bytes([rng.randrange(256)])
    path = os.path.join(tmp, "fuzz.sweep")
    with open(path, "wb") as f:
        f.write(data)
    try:
        plan.expand(sweepfile.load(path))
        read += 1
    except SweepError as e:
        msg = str(e)
        assert "\n" not in msg and msg.startswith(path), f"case {i}: {msg!r}"
        refused += 1
print(f"damaged sweep files: {read} read, {refused} refused with one line")
assert refused > 1000 and read > 10, "the mutations do not reach both outcomes"
PY
echo "plan: ok"
