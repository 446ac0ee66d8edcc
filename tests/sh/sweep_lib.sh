# Shared by the skog-sweep tests (sourced after cli_lib.sh): a small flat
# track and a small sweep over it, tyre x payload, short runs (the start
# at rest, about 1000 steps at dt 2 ms, costs more than a 0.3 m drive, 550).
#   sweep_setup N_PAYLOADS DISTANCE   writes $tmp/flat.grid, copies of the
#                                     100 and 300 kPa tyres ($tmp/t100.tir,
#                                     t300.tir, so that a test may change one)
#                                     and $tmp/s.sweep: 2 x N_PAYLOADS runs
#   wait_until SECONDS CMD...         polls CMD every 0.1 s, bounded
sw=$b/bin/skog-sweep

sweep_setup() {
  "$b/bin/skog-track" flat -o "$tmp/flat.grid" --length 12 --width 5 --cell 0.05
  cp "$top/tyres/forestry_600_55_26.5_100kPa.tir" "$tmp/t100.tir"
  cp "$top/tyres/forestry_600_55_26.5_300kPa.tir" "$tmp/t300.tir"
  payloads=$(seq 0 6000 $((6000 * ($1 - 1))) | tr '\n' ' ')
  cat >"$tmp/s.sweep" <<S
skog-sweep 1
[sweep]
name = small
[base]
machine = $top/machines/valmet840.machine
track = flat.grid
speed = 1
distance = $2
dt = 0.002
[factors]
tyre = t100.tir t300.tir
payload = $payloads
S
}

wait_until() {
  wait_limit=$1
  shift
  wait_n=0
  until "$@"; do
    wait_n=$((wait_n + 1))
    [ $wait_n -le $((wait_limit * 10)) ] || return 1
    sleep 0.1
  done
}

complete_count() { # RESULTS: the runs with a stamp
  ls "$1"/runs/*/done 2>/dev/null | wc -l
}

exits() { # CODE CMD...: like expect, for commands that report several lines
  expect_many_lines=1
  expect "$@"
  expect_many_lines=
}
