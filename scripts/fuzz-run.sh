#!/bin/sh
# Runs one libFuzzer target for FUZZ_SECONDS over its seed corpus.
#
#   fuzz-run.sh BUILD/fuzz/NAME
#
# Seeds: tests/fuzz/corpus/NAME/ (read only); new inputs go to
# BUILD/fuzz/NAME.corpus/ so that the repository is never written.
# A dictionary tests/fuzz/NAME.dict is used when present.
set -eu
prog=$1
name=$(basename "$prog")
here=$(cd "$(dirname "$0")/.." && pwd)
seeds="$here/tests/fuzz/corpus/$name"
work="$prog.corpus"
mkdir -p "$work"
set -- -max_total_time="${FUZZ_SECONDS:-10}" -timeout=10 -rss_limit_mb=2048 \
  -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$prog-"
[ -f "$here/tests/fuzz/$name.dict" ] && set -- "$@" -dict="$here/tests/fuzz/$name.dict"
[ -d "$seeds" ] && set -- "$@" "$work" "$seeds" || set -- "$@" "$work"
# The CPU seconds too (BUILD/fuzz/NAME.cpu), so that fuzz-summary.sh can
# give executions per CPU second: on a shared machine the wall clock's rate
# says more about the other jobs than about the target.
if [ -x /usr/bin/time ]; then
  exec /usr/bin/time -f '%U %S' -o "$prog.cpu" "$prog" "$@"
fi
exec "$prog" "$@"
