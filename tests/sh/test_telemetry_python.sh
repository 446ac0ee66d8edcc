#!/bin/sh
# The Python bindings (lcm-gen's, $BUILD/lcmtypes/python) with the PyPI
# package lcm, in a virtual environment this test creates (kept under
# $BUILD/telemetry-venv so that a rerun is fast): lcm.EventLog reads a log
# skog-telemetry-demo wrote directly, every message decodes by its
# fingerprint, the counts are skog-log's, and the values are skog-log csv's
# to the last bit. Fails (does not skip) when pip cannot install lcm.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
sl=$b/bin/skog-log
demo=$b/bin/skog-telemetry-demo
venv=$b/telemetry-venv
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

if ! "$venv/bin/python" -c 'import lcm' 2> /dev/null; then
  rm -rf "$venv"
  python3 -m venv "$venv" || fail "python3 -m venv failed (Debian: python3-venv)"
  "$venv/bin/pip" install --quiet --disable-pip-version-check lcm \
    || fail "pip could not install the PyPI package lcm"
fi
"$venv/bin/python" -c 'import lcm' || fail "the venv has no lcm module"

"$demo" --lcm "$tmp/run.lcm" --time 0.5 --quiet
"$sl" csv "$tmp/run.lcm" SKOG_TYRES -o "$tmp/tyres.csv"
"$sl" csv "$tmp/run.lcm" SKOG_ELEMENTS_2 -o "$tmp/elements.csv"
"$sl" info "$tmp/run.lcm" | awk '$1 ~ /^SKOG_/ && NF == 10 { print $1, $4 }' | sort > "$tmp/counts.skog-log"

cat > "$tmp/read_log.py" <<'PY'
"""Reads a Skog telemetry log with the PyPI lcm package and the generated
skog bindings; checks it against skog-log's CSV of the same log."""
import csv
import struct
import sys

import lcm
import skog

log_path, tyres_csv, elements_csv, counts_out = sys.argv[1:5]
types = {t._get_packed_fingerprint(): t
         for t in (skog.tyre_forces_t, skog.tyre_elements_t, skog.machine_state_t, skog.run_info_t)}
counts, tyres, elements2 = {}, [], []
for event in lcm.EventLog(log_path, "r"):
    kind = types.get(event.data[:8])
    if kind is None:
        sys.exit("unknown fingerprint on %s" % event.channel)
    msg = kind.decode(event.data)
    counts[event.channel] = counts.get(event.channel, 0) + 1
    if event.channel == "SKOG_TYRES":
        tyres.append(msg)
    elif event.channel == "SKOG_ELEMENTS_2":
        elements2.append(msg)
    elif event.channel == "SKOG_RUN":
        assert msg.ntyres == 8 and msg.tyre_names[7] == "rear_right_2", msg.tyre_names
        assert msg.software.startswith("skog "), msg.software
with open(counts_out, "w") as f:
    for channel in sorted(counts):
        f.write("%s %d\n" % (channel, counts[channel]))


def same(text, value):
    # skog-log prints the shortest text that reads back exactly.
    return float(text) == value


def same32(text, value):
    # float32 fields: the shortest text that reads back as the same float.
    return struct.unpack("f", struct.pack("f", float(text)))[0] == value


rows = list(csv.DictReader(open(tyres_csv)))
assert len(rows) == len(tyres) == 500, (len(rows), len(tyres))
for row, m in zip(rows, tyres):
    assert int(row["utime"]) == m.utime and int(row["step"]) == m.step
    for i in range(m.ntyres):
        for name in ("fz", "fx", "slip_ratio", "deflection", "area_elements", "contact_z"):
            assert same(row["%s[%d]" % (name, i)], getattr(m, name)[i]), (name, i, m.step)
        assert int(row["flags[%d]" % i]) == m.flags[i]
rows = list(csv.DictReader(open(elements_csv)))
assert len(rows) == len(elements2) == 10
for row, m in zip(rows, elements2):
    # By default the elements touching the ground: some, and all in contact.
    assert m.tyre == 2 and 0 < m.nelements == len(m.pressure) < m.ndiscs * m.elements_per_disc
    assert all(m.in_contact) and all(0 <= d < m.ndiscs for d in m.disc)
    for k in range(m.nelements):
        assert same32(row["pressure[%d]" % k], m.pressure[k]), (k, row["pressure[%d]" % k])
        assert same32(row["tip_z[%d]" % k], m.tip_z[k])
        assert int(row["in_contact[%d]" % k]) == m.in_contact[k]
print("python: %d tyre messages, mean fz %.1f N" % (
    len(tyres), sum(sum(m.fz) for m in tyres) / (8 * len(tyres))))
PY
PYTHONPATH=$b/lcmtypes/python "$venv/bin/python" "$tmp/read_log.py" "$tmp/run.lcm" "$tmp/tyres.csv" \
  "$tmp/elements.csv" "$tmp/counts.python" || fail "the Python check failed"
diff "$tmp/counts.skog-log" "$tmp/counts.python" || fail "Python counts differ from skog-log's"
echo "ok: $(wc -l < "$tmp/counts.python") channels decoded in Python"
