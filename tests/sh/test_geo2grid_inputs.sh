#!/bin/sh
# geo2grid's readers through the tool, each on a small file of its own:
# what they take from the file (units, offsets, ids, friction, axes) shows
# in the grid's extent and ranges.
set -eu
g2g=$BUILD/bin/geo2grid
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
check() { msg=$1; shift; if ! "$@"; then echo "FAIL: $msg"; cat "$t/info" 2>/dev/null; exit 1; fi; }

# ADAMS: millimetres, an offset, ids from 0, friction per element.
cat >"$t/road.rdf" <<'EOF2'
$ a 1 m x 1 m patch in mm, moved by the offset
[MDI_HEADER]
FILE_TYPE = 'rdf'
[UNITS]
 LENGTH = 'mm'
[MODEL]
 METHOD = '3D'
[OFFSET]
 X = 1000.0
 Y = -500.0
 Z = 10.0
[NODES]
 NUMBER_OF_NODES = 4
{ node x_value y_value z_value }
 0 0 0 0
 1 1000 0 100
 2 1000 1000 100
 3 0 1000 0
[ELEMENTS]
 NUMBER_OF_ELEMENTS = 2
{ node_1 node_2 node_3 mu }
 0 1 2 0.9
 0 2 3 0.3
EOF2
"$g2g" --quiet --cell 0.1 "$t/road.rdf" -o "$t/road.grid"
"$g2g" info "$t/road.grid" >"$t/info"
check "ADAMS extent (mm and offset)" grep -q '^extent: *x 1.0000 .. 2.0000 (1.0000 m), y -0.5000 .. 0.5000' "$t/info"
check "ADAMS heights (offset Z in mm)" grep -q '^height: *0.0100 .. 0.1100' "$t/info"
check "ADAMS friction column" grep -q '^friction: *0.3 .. 0.9' "$t/info"
check "ADAMS: its own triangles" grep -q "triangles: 2 (the input's own)" "$t/info"

# OBJ, y up: (x, y, z) is easting x, northing -z, up y.
printf 'v 0 0 0\nv 2 0 0\nv 2 1 -3\nv 0 1 -3\nf 1 2 3 4\n' >"$t/m.obj"
"$g2g" --quiet --obj-up y --cell 0.5 "$t/m.obj" -o "$t/m.grid"
"$g2g" info "$t/m.grid" >"$t/info"
check "OBJ y-up extent" grep -q '^extent: *x 0.0000 .. 2.0000 (2.0000 m), y 0.0000 .. 3.0000' "$t/info"
check "OBJ y-up heights" grep -q '^height: *0.0000 .. 1.0000' "$t/info"

# XYZ: a header in another order, semicolons, friction.
printf 'mu;z;y;x\n0.5;0;0;0\n0.5;1;0;1\n0.6;1;1;1\n0.6;0;1;0\n' >"$t/p.csv"
"$g2g" --quiet --cell 0.5 --interp linear "$t/p.csv" -o "$t/p.grid"
"$g2g" info "$t/p.grid" >"$t/info"
check "CSV header: dz/dx of z = x" grep -q '^dz/dx: *1.0000 .. 1.0000' "$t/info"
check "CSV friction" grep -q '^friction: *0.5 .. 0.6' "$t/info"

# Geodimeter: an area file gives the station, the job (DMS, feet, CRLF)
# measures from it; --units overrides label 23.
printf '5=ST\r\n37=100\r\n38=200\r\n39=10\r\n5=RO\r\n37=200\r\n38=200\r\n39=10\r\n' >"$t/ctl.are"
# bearing to RO: 0; readings of 90, 180, 270 degrees (DDD.MMSS), zenith 90
{ printf '2=ST\r\n3=0\r\n23=1122\r\n62=RO\r\n7=0.0000\r\n'
  for p in 1:90 2:180 3:270 4:45; do
    n=${p%%:*}; a=${p#*:}
    printf '5=P%s\r\n6=0\r\n7=%s.0000\r\n8=90.0000\r\n9=10\r\n' "$n" "$a"
  done; } >"$t/obs.job"
"$g2g" points --quiet "$t/ctl.are" "$t/obs.job" | grep 'P1$' >"$t/p1"
# 10 ft east of the station: 200 + 3.048
check "job from an area file's station, DMS and feet" grep -q '^203.048000 100.000000 10.000000 # P1$' "$t/p1"
"$g2g" points --quiet --units deg,m "$t/ctl.are" "$t/obs.job" | grep 'P1$' >"$t/p1"
check "--units deg,m over label 23" grep -q '^210.000000 100.000000 10.000000 # P1$' "$t/p1"
# a point measured twice: a warning naming both, the first kept
printf '5=A\n37=0\n38=0\n39=1\n5=B\n37=0\n38=1\n39=1\n5=C\n37=1\n38=0\n39=1\n5=A\n37=5\n38=5\n39=5\n' >"$t/dup.are"
"$g2g" --cell 0.5 "$t/dup.are" -o "$t/dup.grid" 2>"$t/err"
check "duplicate warned" grep -q "dup.are:13: 5=A: point already surveyed ($t/dup.are:1): the first is kept" "$t/err"
"$g2g" info "$t/dup.grid" >"$t/info"
check "duplicate: the first kept" grep -q '^height: *1.0000 .. 1.0000' "$t/info"
echo ok
