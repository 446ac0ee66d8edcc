#!/bin/sh
# Every tool's outputs against a hostile or careless user (tools/shared/
# outset.h): a device node, a FIFO or a symbolic link named as an output
# is never replaced (devices are private nodes made by mknod here, never
# the real /dev); an output that is a folder, or the same file as an input
# or another output, is refused before anything is written; a failed run
# (a later output that cannot be written, a full disk as a tiny ulimit -f)
# leaves every existing file as it was and no temporary behind; an
# interrupted geo2grid removes its temporaries; skog-sim refuses to
# "append" to an LCM log it would replace.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
g2g=$b/bin/geo2grid
sim=$b/bin/skog-sim
rig=$b/bin/skog-rig
fit=$b/bin/skog-fit
slog=$b/bin/skog-log
mk=$b/bin/skog-track
cli_tool=skog
. "$top/tests/sh/cli_lib.sh"
d=$tmp/d
mkdir "$d" "$d/folder" "$tmp/tmpdir"
export TMPDIR=$tmp/tmpdir

# $1 tool name, then the command: exit 1 with one line "TOOL: ..."
refused() {
  cli_tool=$1
  shift
  expect 1 "$@"
}
no_temporaries() {
  left=$(ls -a "$d" "$tmp/tmpdir" | grep -e '\.tmp-' -e '\.tmp[0-9]' || true)
  [ -z "$left" ] || fail "temporaries left behind: $left"
}
unchanged() { # file, its expected content
  [ -f "$1" ] && [ ! -L "$1" ] && [ "$(cat "$1")" = "$2" ] || fail "$1 was replaced or changed"
}

# the inputs: a small survey, a track, a measured table, a log
for x in 0 1 2 3 4; do for y in 0 1 2 3 4; do echo "$x $y 0.$((x * y))"; done; done >"$d/s.xyz"
"$mk" flat -o "$d/t.grid" --length 14 --width 5 --cell 0.1
m=$top/machines/valmet840.machine
table=$top/tyres/measured/forestry_600_55_26.5_100kPa_flat.csv
tyre=$(ls "$top"/tyres/*100*kPa*.tir | head -n 1)
cp "$table" "$d/in.csv"
"$sim" --machine "$m" --track "$d/t.grid" --time 0.05 --quiet --lcm "$d/run.lcm"
g2g_run() { "$g2g" --quiet "$d/s.xyz" --cell 0.5 "$@"; }
sim_run() { "$sim" --machine "$m" --track "$d/t.grid" --time 0.05 --quiet "$@"; }

# --- devices: written through (or the device's error), never replaced
echo "- devices: written through (or the device's error), never replaced"
if mknod "$d/null" c 1 3 2>/dev/null && mknod "$d/full" c 1 7 2>/dev/null; then
  is_dev() { [ -c "$d/null" ] && [ -c "$d/full" ] || fail "a device node was replaced: $*"; }
  cli_tool=geo2grid
  expect 0 g2g_run -o "$d/null" --png "$d/null"
  is_dev geo2grid
  refused geo2grid g2g_run -o "$d/full"
  grep -q "full: cannot write: No space left on device" "$tmp/err" || fail "geo2grid: $(cat "$tmp/err")"
  is_dev geo2grid
  cli_tool=skog-sim
  expect 0 sim_run --csv "$d/null" --summary "$d/null" --lcm "$d/null"
  is_dev skog-sim
  refused skog-sim sim_run --summary "$d/full"
  is_dev skog-sim
  cli_tool=skog-rig
  expect 0 "$rig" static --tyre "$tyre" --deflections 0.05 -o "$d/null" --no-png --quiet
  refused skog-rig "$rig" static --tyre "$tyre" --deflections 0.05 -o "$d/full" --no-png --quiet
  is_dev skog-rig
  cli_tool=skog-log
  expect 0 "$slog" csv "$d/run.lcm" SKOG_TYRES -o "$d/null"
  refused skog-log "$slog" csv "$d/run.lcm" SKOG_TYRES -o "$d/full"
  is_dev skog-log
  cli_tool=skog-track
  expect 0 "$mk" flat -o "$d/null" --length 2 --width 2 --cell 0.5
  is_dev skog-track
  no_temporaries
else
  echo "(no mknod here: device nodes not tested)"
fi

# --- a FIFO: written through to its reader
echo "- a FIFO: written through to its reader"
mkfifo "$d/fifo"
cat "$d/fifo" >"$tmp/from-fifo" &
cli_tool=skog-rig
expect 0 "$rig" static --tyre "$tyre" --deflections 0.05 -o "$d/fifo" --no-png --quiet
wait
[ -p "$d/fifo" ] || fail "the FIFO was replaced"
grep -q '^0.05,' "$tmp/from-fifo" || fail "the FIFO's reader got no table"

# --- a symbolic link: its target replaced, the link kept
echo "- a symbolic link: its target replaced, the link kept"
echo old >"$d/target.csv"
ln -s target.csv "$d/link.csv"
expect 0 "$rig" static --tyre "$tyre" --deflections 0.05 -o "$d/link.csv" --no-png --quiet
[ -L "$d/link.csv" ] || fail "the symbolic link was replaced"
grep -q '^0.05,' "$d/target.csv" || fail "the link's target was not written"
ln -s nowhere.csv "$d/dangling.csv"
refused skog-rig "$rig" static --tyre "$tyre" --deflections 0.05 -o "$d/dangling.csv" --no-png --quiet
grep -q "symbolic link to nothing" "$tmp/err" || fail "dangling link: $(cat "$tmp/err")"
[ -L "$d/dangling.csv" ] && [ ! -e "$d/nowhere.csv" ] || fail "a dangling link was followed"

# --- a failed run replaces nothing: a later output is a folder
echo "- a failed run replaces nothing: a later output is a folder"
echo old >"$d/a.grid"
refused geo2grid g2g_run -o "$d/a.grid" --png "$d/folder"
grep -q "folder: is a folder" "$tmp/err" || fail "geo2grid: $(cat "$tmp/err")"
unchanged "$d/a.grid" old
echo old >"$d/r.csv"
refused skog-sim sim_run --csv "$d/r.csv" --summary "$d/folder"
unchanged "$d/r.csv" old
refused skog-sim sim_run --csv "$d/r.csv" --plot "$d/nodir/p"
unchanged "$d/r.csv" old
echo old >"$d/s.csv"
refused skog-rig "$rig" static --tyre "$tyre" --deflections 0.05 -o "$d/s.csv" --png "$d/folder"
unchanged "$d/s.csv" old
echo old >"$d/f.tir"
refused skog-fit "$fit" --data "$d/in.csv" -o "$d/f.tir" --residuals "$d/folder" --no-png
unchanged "$d/f.tir" old
no_temporaries

# --- a full disk (ulimit -f, SIGXFSZ ignored so that write fails)
echo "- a full disk (ulimit -f, SIGXFSZ ignored so that write fails)"
echo old >"$d/big.grid"
echo old >"$d/big.png"
cli_tool=geo2grid
set +e
(trap '' XFSZ; ulimit -f 2; "$g2g" --quiet "$d/s.xyz" --cell 0.01 -o "$d/big.grid" --png "$d/big.png") \
  2>"$tmp/err"
rc=$?
set -e
[ $rc -eq 1 ] || fail "geo2grid on a full disk: exit $rc: $(cat "$tmp/err")"
grep -q "big.grid" "$tmp/err" || fail "geo2grid on a full disk: $(cat "$tmp/err")"
unchanged "$d/big.grid" old
unchanged "$d/big.png" old
no_temporaries

# --- an output that is an input or another output, by device and inode
echo "- an output that is an input or another output, by device and inode"
cp "$table" "$d/in.csv"
refused skog-fit "$fit" --data "$d/in.csv" -o "$d/in.csv"
grep -q "is also an input" "$tmp/err" || fail "skog-fit: $(cat "$tmp/err")"
cmp -s "$table" "$d/in.csv" || fail "skog-fit destroyed its measured table"
ln "$d/in.csv" "$d/hard.csv"
refused skog-fit "$fit" --data "$d/in.csv" -o "$d/out.tir" --residuals "$d/hard.csv"
cmp -s "$table" "$d/in.csv" || fail "skog-fit destroyed its measured table through a hard link"
cp "$d/t.grid" "$tmp/t.grid.orig"
refused skog-sim sim_run --csv "$d/t.grid"
grep -q "is also an input" "$tmp/err" || fail "skog-sim: $(cat "$tmp/err")"
refused skog-sim sim_run --csv "$d/../d/./t.grid"
cmp -s "$tmp/t.grid.orig" "$d/t.grid" || fail "skog-sim replaced its track"
refused skog-sim sim_run --csv "$d/x.csv" --summary "$d/../d/x.csv"
grep -q "is also the output" "$tmp/err" || fail "skog-sim: $(cat "$tmp/err")"
refused geo2grid g2g_run -o "$d/x.grid" --png "$d/x.grid"
grep -q "is also the output" "$tmp/err" || fail "geo2grid: $(cat "$tmp/err")"
[ ! -e "$d/x.grid" ] || fail "geo2grid wrote x.grid twice over"
refused geo2grid g2g_run -o "$d/s.xyz"
refused skog-log "$slog" csv "$d/run.lcm" SKOG_TYRES -o "$d/run.lcm"
refused skog-rig "$rig" static --tyre "$tyre" --measured "$d/in.csv" --deflections 0.05 -o "$d/in.csv" --no-png
cmp -s "$table" "$d/in.csv" || fail "skog-rig destroyed its measured table"
no_temporaries

# --- skog-sim --lcm file://X?mode=a would replace X: refused
echo "- skog-sim --lcm file://X?mode=a would replace X: refused"
cp "$d/run.lcm" "$tmp/run.lcm.orig"
refused skog-sim sim_run --lcm "file://$d/run.lcm?mode=a"
grep -q "mode=a" "$tmp/err" || fail "append not named: $(cat "$tmp/err")"
cmp -s "$tmp/run.lcm.orig" "$d/run.lcm" || fail "the existing log was replaced"

# --- geo2grid interrupted while its outputs wait: no temporary left
echo "- geo2grid interrupted while its outputs wait: no temporary left"
# The grid waits in its temporary while the FIFO's publish waits for a reader.
rm -f "$d/fifo"
mkfifo "$d/fifo"
for sig in INT TERM; do
  "$g2g" --quiet "$d/s.xyz" --cell 0.5 -o "$d/g.grid" --png "$d/fifo" 2>/dev/null &
  pid=$!
  n=0
  while [ -z "$(ls -a "$d" | grep '\.g\.grid\.tmp-' || true)" ] && [ $n -lt 100 ]; do
    sleep 0.1
    n=$((n + 1))
  done
  [ $n -lt 100 ] || fail "geo2grid never reserved its outputs"
  kill -$sig $pid
  set +e
  wait $pid
  rc=$?
  set -e
  [ $rc -gt 128 ] || fail "geo2grid was not ended by SIG$sig (exit $rc)"
  no_temporaries
  [ ! -e "$d/g.grid" ] || fail "an interrupted geo2grid left g.grid"
done

# --- geo2grid interrupted while the library saves the grid: no temporary
# The signals are held then, but only in the thread that holds them; a
# library's thread (OpenBLAS, through GDAL) took the signal and ended the
# process with the library's NAME.tmp.PID.0 left (1 run in 20 of the case
# above). A grid of 1001 x 1001 nodes (32 MB) keeps the save going while
# the signal is sent as soon as the library's temporary appears.
echo "- geo2grid interrupted while the library saves the grid: no temporary left"
for sig in INT TERM INT TERM; do
  "$g2g" --quiet "$d/s.xyz" --cell 0.004 -o "$d/g.grid" 2>/dev/null &
  pid=$!
  while kill -0 $pid 2>/dev/null && [ -z "$(ls -a "$d" | grep '\.tmp\.[0-9]' || true)" ]; do :; done
  kill -$sig $pid 2>/dev/null || true
  set +e
  wait $pid
  set -e
  no_temporaries
done

echo "ok: outputs against device nodes, FIFOs, links, folders, aliases, a full disk, signals"
