#!/bin/sh
# Round trips through the other formats geo2grid writes:
#  - survey -> grid + ADAMS road; ADAMS road -> grid: the same grid (the
#    road holds the triangulated survey with 17 digits), linear and cubic;
#  - grid -> ADAMS -> grid: heights at the nodes kept (they are the road's
#    nodes);
#  - grid -> OpenCRG (LDFI) -> grid: heights kept to the format's 14
#    significant digits;
#  - ESRI ASCII grids read by GDAL (gdalinfo): size, origin, pixel size and
#    height range as geo2grid info says;
#  - the linear grid is GDAL's: gdal_grid -a linear interpolates on the
#    same Delaunay triangles, so on the same points both grids agree (to
#    the 10 digits of the ESRI files).
set -eu
g2g=$BUILD/bin/geo2grid
synth=$BUILD/geo2grid/g2g_synth
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
"$synth" survey --len 10 --width 3 --stones 6 >"$t/s.xyz"
num() { echo "$1" | awk -v k="$2" '{for (i = 1; i < NF; i++) if ($i == k) print $(i + 1)}'; }
below() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a != "" && a + 0 <= b + 0) }'; }

for interp in linear cubic; do
  "$g2g" --quiet --interp $interp "$t/s.xyz" -o "$t/a.grid" --adams "$t/a.rdf" --crg "$t/a.crg"
  grep -q "METHOD             = '3D'" "$t/a.rdf"
  "$g2g" --quiet --interp $interp "$t/a.rdf" -o "$t/b.grid"
  d=$("$synth" compare "$t/a.grid" "$t/b.grid")
  echo "survey -> ADAMS -> grid ($interp): $d"
  for k in z dzdx dzdy mu; do
    below "$(num "$d" $k)" 1e-12 || { echo "FAIL: ADAMS round trip: $k differs"; exit 1; }
  done
  # OpenCRG: same lattice, heights at the nodes
  "$g2g" --quiet --interp linear "$t/a.crg" -o "$t/c.grid"
  d=$("$synth" compare "$t/a.grid" "$t/c.grid")
  echo "grid -> OpenCRG -> grid ($interp): $d"
  below "$(num "$d" z)" 1e-9 || { echo "FAIL: OpenCRG round trip: z differs"; exit 1; }
  below "$(num "$d" origin)" 1e-12 || { echo "FAIL: OpenCRG round trip: origin differs"; exit 1; }
  # a grid as input: its nodes become the road's nodes
  "$g2g" --quiet --interp linear "$t/a.grid" --adams "$t/g.rdf" -o "$t/g.grid"
  "$g2g" --quiet --interp linear "$t/g.rdf" -o "$t/h.grid"
  d=$("$synth" compare "$t/a.grid" "$t/h.grid")
  echo "grid -> ADAMS -> grid ($interp): $d"
  below "$(num "$d" z)" 1e-12 || { echo "FAIL: grid -> ADAMS -> grid: z differs"; exit 1; }
  below "$(num "$d" mu)" 1e-12 || { echo "FAIL: grid -> ADAMS -> grid: mu differs"; exit 1; }
done

command -v gdalinfo >/dev/null 2>&1 || { echo "FAIL: gdalinfo missing (Debian gdal-bin; make deps)"; exit 1; }
"$g2g" --quiet "$t/s.xyz" -o "$t/e.grid" --esri "$t/e"
for layer in z dzdx dzdy mu; do [ -s "$t/e_$layer.asc" ] || { echo "FAIL: no e_$layer.asc"; exit 1; }; done
gdalinfo -stats "$t/e_z.asc" >"$t/gdal" 2>&1
cat "$t/gdal" | grep -E 'Driver|Size is|Origin|Pixel Size|Minimum'
grep -q 'Driver: AAIGrid' "$t/gdal"
"$g2g" info "$t/e.grid" >"$t/info"
nx=$(awk '/^size:/ {print $2}' "$t/info")
ny=$(awk '/^size:/ {print $4}' "$t/info")
grep -q "Size is $nx, $ny" "$t/gdal" || { echo "FAIL: GDAL size is not $nx, $ny"; exit 1; }
# node-centred: GDAL's origin is half a cell up and left of the first row's node
grep -q 'Pixel Size = (0.020000000000000,-0.020000000000000)' "$t/gdal"
grep -q 'Origin = (-0.010000000000000,3.010000000000000)' "$t/gdal" || { echo "FAIL: GDAL origin"; exit 1; }
zmin=$(awk '/^height:/ {print $2}' "$t/info")
zmax=$(awk '/^height:/ {print $4}' "$t/info")
gmin=$(sed -n 's/.*STATISTICS_MINIMUM=//p' "$t/gdal")
gmax=$(sed -n 's/.*STATISTICS_MAXIMUM=//p' "$t/gdal")
echo "heights: geo2grid $zmin .. $zmax, GDAL $gmin .. $gmax"
# GDAL reads the values as float32 (7 digits); info prints 4 decimals.
awk -v a="$zmin" -v b="$gmin" -v c="$zmax" -v d="$gmax" \
  'BEGIN { if ((a - b) ^ 2 > 1e-8 || (c - d) ^ 2 > 1e-8) { print "FAIL: ranges differ"; exit 1 } }'
command -v gdal_grid >/dev/null 2>&1 || { echo "FAIL: gdal_grid missing (Debian gdal-bin)"; exit 1; }
"$synth" random 3000 --len 10 --width 3 --stones 6 >"$t/r.xyz"
"$g2g" --quiet --interp linear --cell 0.05 --crop 0,10,0,3 "$t/r.xyz" --esri "$t/lin"
{ echo x,y,z; tr ' ' ',' <"$t/r.xyz"; } >"$t/r.csv"
cat >"$t/r.vrt" <<VRT
<OGRVRTDataSource><OGRVRTLayer name="r"><SrcDataSource>$t/r.csv</SrcDataSource>
<GeometryType>wkbPoint</GeometryType><GeometryField encoding="PointFromColumns" x="x" y="y" z="z"/>
</OGRVRTLayer></OGRVRTDataSource>
VRT
gdal_grid -q -a linear -txe -0.025 10.025 -tye -0.025 3.025 -outsize 201 61 -ot Float64 \
  -of GTiff -l r "$t/r.vrt" "$t/gdal.tif"
gdal_translate -q -of AAIGrid "$t/gdal.tif" "$t/gdal.asc"
data() { grep -v '^[A-Za-z]' "$1" | tr -s ' ' '\n' | grep -v '^$'; }
data "$t/lin_z.asc" >"$t/ours"
data "$t/gdal.asc" >"$t/theirs"
[ "$(wc -l <"$t/ours")" -eq $((201 * 61)) ] || { echo "FAIL: our grid has $(wc -l <"$t/ours") values"; exit 1; }
paste "$t/ours" "$t/theirs" | awk '
  { d = $1 - $2; if (d < 0) d = -d; if (d > m) m = d; n++ }
  END { printf "linear against gdal_grid -a linear: %d nodes, largest difference %.3g m\n", n, m
        if (n != 201 * 61 || m > 1e-7) { print "FAIL"; exit 1 } }'
echo ok
