# Shared by the command-line tests (sourced, not run: run-tests.sh runs
# only test_*.sh). Before sourcing, set cli_tool to the program's name as
# it prefixes its messages (e.g. skog-sim). Gives:
#   $tmp      a scratch folder, removed on exit
#   fail MSG  prints FAIL: MSG and exits 1
#   expect CODE CMD...
#             runs CMD with its stdout in $tmp/out and stderr in $tmp/err;
#             the exit status must be CODE, and a failure's stderr must be
#             one line starting with "$cli_tool: " (any number of lines
#             while expect_many_lines is set).
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

expect() {
  want=$1
  shift
  set +e
  "$@" >"$tmp/out" 2>"$tmp/err"
  got=$?
  set -e
  [ "$got" -eq "$want" ] || { cat "$tmp/out" "$tmp/err"; fail "exit $got, expected $want: $*"; }
  if [ "$want" -ne 0 ] && [ -z "${expect_many_lines:-}" ]; then
    [ "$(wc -l <"$tmp/err")" -eq 1 ] || { cat "$tmp/err"; fail "stderr is not one line: $*"; }
    grep -q "^$cli_tool: " "$tmp/err" ||
      fail "message does not start with '$cli_tool: ': $(cat "$tmp/err")"
  fi
}
