#!/bin/sh
# geo2grid and GDAL rasters: a single-band GeoTIFF DEM (made here with
# gdal_translate from the tool's own ESRI grid, SWEREF99 TM, nodata -9999
# over a block of pixels) as input, its nodata outside the survey and its
# CRS in the provenance; --geotiff written back, which gdalinfo reads with
# the same CRS, geotransform, nodata and heights; damaged rasters refused
# with one line.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
cli_tool=geo2grid
. "$here/tests/sh/cli_lib.sh"
g2g=$BUILD/bin/geo2grid
cd "$tmp"
command -v gdal_translate >/dev/null || fail "gdal_translate missing (Debian gdal-bin: make deps)"

"$BUILD/geo2grid/g2g_synth" survey --len 10 --width 4.5 --stones 12 --seed 5 >sf.xyz
"$g2g" --quiet --cell 0.1 sf.xyz -o sf.grid --esri sf
# A 10 x 5 block of nodata in the middle (rows 7..11, columns 31..40 of the body).
awk 'NR <= 6 || NR < 13 || NR > 17 { print; next }
     { for (i = 31; i <= 40; i++) $i = -9999; print }' sf_z.asc >holes.asc
gdal_translate -q -a_srs EPSG:3006 -a_nodata -9999 holes.asc dem.tif

expect 0 "$g2g" --quiet --cell 0.1 dem.tif -o back.grid --geotiff out.tif
"$g2g" info back.grid >info
grep -q '^  crs: PROJCS\["SWEREF99 TM".*AUTHORITY\["EPSG","3006"\]\]$' info || fail "no CRS in the provenance"
grep -q 'inputs: dem.tif (gdal, ' info || fail "input not named"
out=$(sed -n 's/^  outside: \([0-9]*\) nodes.*/\1/p' info)
[ "$out" -ge 50 ] || fail "nodata not outside: $out nodes outside"

# gdalinfo reads back the CRS, the geotransform and nodata exactly.
[ "$(gdalsrsinfo -o wkt1 out.tif)" = "$(gdalsrsinfo -o wkt1 dem.tif)" ] || fail "CRS differs"
# The grid's nodes are multiples of the cell, so the origin agrees with the
# DEM's to rounding (1e-15 m here), not bit for bit.
gdalinfo dem.tif | grep -E '^(Origin|Pixel Size) ' | tr -c '0-9.e\n-' ' ' >a
gdalinfo out.tif | grep -E '^(Origin|Pixel Size) ' | tr -c '0-9.e\n-' ' ' >b
paste -d' ' a b | awk '{ n = NF / 2; for (i = 1; i <= n; i++) { d = $i - $(i + n); if (d < 0) d = -d;
  if (d > 1e-9) bad = 1 } } END { exit bad }' || fail "geotransform differs: $(cat a b)"
gdalinfo out.tif | grep -q 'NoData Value=-9999$' || fail "no nodata -9999"
# The heights: every pixel with data is the DEM's, to rounding; nodata where
# the survey has no cell.
gdal_translate -q -of AAIGrid dem.tif a.asc
gdal_translate -q -of AAIGrid out.tif b.asc
worst=$(paste -d' ' a.asc b.asc | awk 'NR > 6 { n = NF / 2; for (i = 1; i <= n; i++) {
  x = $i; y = $(i + n); if (x == -9999) continue; if (y == -9999) { lost++; continue }
  d = x - y; if (d < 0) d = -d; if (d > w) w = d } } END { printf "%g %d\n", w, lost }')
echo "GeoTIFF back: largest height difference, pixels lost: $worst"
set -- $worst
awk -v w="$1" 'BEGIN { exit !(w < 1e-9) }' || fail "heights differ by $1"
[ "$2" -lt 60 ] || fail "$2 pixels with data lost"

# Damaged or unsuitable rasters: one line, exit 1, no output.
printf 'not a tiff' >bad.tif
expect 1 "$g2g" bad.tif -o x.grid
grep -q "bad.tif: GDAL cannot read it" "$tmp/err" || fail "bad.tif: $(cat "$tmp/err")"
head -c 3000 dem.tif >cut.tif
expect 1 "$g2g" cut.tif -o x.grid
gdal_translate -q -b 1 -b 1 dem.tif two.tif
expect 1 "$g2g" two.tif -o x.grid
grep -q "two.tif: 2 bands: an elevation model has one" "$tmp/err" || fail "two bands: $(cat "$tmp/err")"
[ ! -e x.grid ] || fail "a failed run left x.grid"
echo ok
