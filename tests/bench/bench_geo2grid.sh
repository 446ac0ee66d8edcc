#!/bin/sh
# geo2grid bench: 10^5 to 10^7 survey points of the analytic stone field
# (tests/geo2grid/stone_field.h: 25 m x 5 m, 20 paraboloid stones)
# onto a 2 cm grid (1251 x 251 nodes), beside GDAL's gdal_grid -a linear on
# the same points. Prints seconds, points per second, peak memory and the
# height error of each grid against the analytic surface. Asserts nothing
# about time.
#
#   sh tests/bench/bench_geo2grid.sh BUILD_DIR
#
# gdal_grid runs at 10^5 points only (at 10^6 it was measured at 108 s and
# 750 MB here); G2G_BENCH_GDAL_1M=1 runs it at 10^6 too. At 10^5 each
# geo2grid row is also printed as a ratio to gdal_grid's time and memory.
# At 10^6 a second survey leaves out the points on the field's edges (the
# hull then has metres-long slivers: the case that once defeated the
# tiled triangulation). At 10^7 only the default (cubic) runs. From
# 250 000 points geo2grid goes tile by tile (docs/geo2grid.md); the grid,
# 314 001 nodes of four doubles and an owner, takes 11 MB, the points 32
# bytes each (320 MB at 10^7).
set -eu
build=$1
g2g=$build/bin/geo2grid
synth=$build/geo2grid/g2g_synth
work=$build/bench/geo2grid.work
mkdir -p "$work"

# Seconds, peak resident kilobytes (GNU time's maximum resident set size)
# and processor seconds (user + system) of a command, through GNU time
# when there is one.
timed() {
  if [ -x /usr/bin/time ]; then
    /usr/bin/time -f '%e %M %U %S' -o "$work/time" "$@" >/dev/null 2>"$work/stderr" || {
      cat "$work/stderr" >&2
      return 1
    }
  else
    s=$(date +%s.%N)
    "$@" >/dev/null 2>"$work/stderr" || return 1
    e=$(date +%s.%N)
    echo "$(echo "$e - $s" | bc) 0 0 0" >"$work/time"
  fi
  read -r secs kb usr sys <"$work/time"
  cpu=$(echo "$usr + $sys" | bc -l)
}

row() { # tool n secs kb errors
  printf '%-22s %8s %8.2f %8.2f %11.0f %8.0f   %s\n' "$1" "$2" "$3" "$cpu" "$(echo "$2 / $3" | bc -l)" \
    "$(echo "$4 / 1024" | bc -l)" "$5"
}

# The machine may be shared: its load beside the figures.
echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null) ($(nproc 2>/dev/null) processors)"
printf '%-22s %8s %8s %8s %11s %8s   %s\n' tool points seconds "cpu s" points/s "peak MB" \
  "height error against the analytic surface (2 cm grid, 1251 x 251 nodes)"
ratio() { # geo2grid's seconds and kilobytes against gdal_grid's
  printf '%-22s %8s   %.3f x the time, %.3f x the peak memory of gdal_grid -a linear\n' "  (ratio)" "$1" \
    "$(echo "$2 / $gsecs" | bc -l)" "$(echo "$3 / $gkb" | bc -l)"
}

for n in 100000 1000000 10000000; do
  "$synth" random "$n" >"$work/p$n.xyz"
  gsecs=
  if command -v gdal_grid >/dev/null 2>&1 &&
    { [ "$n" -le 100000 ] || { [ "$n" -le 1000000 ] && [ "${G2G_BENCH_GDAL_1M:-0}" = 1 ]; }; }; then
    { echo x,y,z; tr ' ' ',' <"$work/p$n.xyz"; } >"$work/p$n.csv"
    cat >"$work/p$n.vrt" <<EOF
<OGRVRTDataSource><OGRVRTLayer name="p$n"><SrcDataSource>$work/p$n.csv</SrcDataSource>
<GeometryType>wkbPoint</GeometryType><GeometryField encoding="PointFromColumns" x="x" y="y" z="z"/>
</OGRVRTLayer></OGRVRTDataSource>
EOF
    # Pixel centres on the same nodes: the extent is half a cell wider.
    timed gdal_grid -q -a linear -txe -0.01 25.01 -tye -0.01 5.01 -outsize 1251 251 \
      -ot Float64 -of GTiff -l "p$n" "$work/p$n.vrt" "$work/gdal$n.tif"
    gsecs=$secs gkb=$kb
    gdal_translate -q -of AAIGrid "$work/gdal$n.tif" "$work/gdal$n.asc"
    row "gdal_grid -a linear" "$n" "$secs" "$kb" "$("$synth" error "$work/gdal$n.asc")"
  elif ! command -v gdal_grid >/dev/null 2>&1; then
    echo "gdal_grid: not installed (Debian gdal-bin): no comparison"
  elif [ "$n" -le 1000000 ]; then
    echo "gdal_grid -a linear   $n: skipped (108 s and 750 MB here; G2G_BENCH_GDAL_1M=1 runs it)"
  fi
  interps="linear cubic"
  [ "$n" -le 1000000 ] || interps=cubic
  for interp in $interps; do
    timed "$g2g" --quiet --no-progress --interp "$interp" --crop 0,25,0,5 "$work/p$n.xyz" \
      -o "$work/g$n-$interp.grid"
    row "geo2grid --interp $interp" "$n" "$secs" "$kb" "$("$synth" error "$work/g$n-$interp.grid")"
    [ -z "$gsecs" ] || ratio "$n" "$secs" "$kb"
  done
  if [ "$n" -eq 1000000 ]; then
    awk '$1 > 0 && $1 < 25 && $2 > 0 && $2 < 5' "$work/p$n.xyz" >"$work/q$n.xyz"
    m=$(wc -l <"$work/q$n.xyz")
    timed "$g2g" --quiet --no-progress --crop 0,25,0,5 "$work/q$n.xyz" -o "$work/q$n.grid"
    row "geo2grid, no edge pts" "$m" "$secs" "$kb" "$("$synth" error "$work/q$n.grid")"
  fi
  rm -f "$work/p$n.xyz" "$work/q$n.xyz" "$work"/*.grid
  echo "load average after $n: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)"
done
rm -f "$work"/*.xyz "$work"/*.csv
