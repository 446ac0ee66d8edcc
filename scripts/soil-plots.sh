#!/bin/sh
# The pictures of docs/soil.md, by skog-rig static --soil and gnuplot:
#   OUTDIR/soil-rigid-wheel.png  a rigid wheel (the 100 kPa tyre's radius
#       and width, one disc of stiff elements) at rest on three soils: the
#       model's sinkage against load beside the quadrature of Bekker's
#       pressure over its arc and Bekker's closed form for a towed wheel
#   OUTDIR/soil-pressure.png     the 100 and 300 kPa tyres on the same
#       soils: sinkage and rut left against load
# and the CSVs they are drawn from (OUTDIR/<soil>-<wheel>.csv).
# Usage: sh scripts/soil-plots.sh OUTDIR (skog-rig on PATH or in build/bin).
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: sh scripts/soil-plots.sh OUTDIR}
mkdir -p "$out"
rig=$(command -v skog-rig || echo "$top/build/bin/skog-rig")
soils="sandy_loam_lll_15 clayey_soil_thailand_38 forest_till_assumed"
loads=5000:50000:5000

# the rigid wheel: the 100 kPa tyre's file with one disc of 360 elements
# a thousand times stiffer than a tyre's, no interradial springs, no damping
sed -e 's/^DISCS .*/DISCS = 1/' -e 's/^ELEMENTS .*/ELEMENTS = 360/' -e 's/^K1 .*/K1 = 1e9/' \
  -e 's/^K2 .*/K2 = 0/' -e 's/^K_INTERRADIAL .*/K_INTERRADIAL = 0/' -e 's/^C_RADIAL .*/C_RADIAL = 0/' \
  -e 's/^SHOULDER_DROP .*/SHOULDER_DROP = 0/' \
  "$top/tyres/forestry_600_55_26.5_100kPa.tir" >"$out/rigid_wheel.tir"
for s in $soils; do
  "$rig" static --tyre "$out/rigid_wheel.tir" --soil "$top/soils/$s.soil" --loads $loads \
    --no-png --quiet -o "$out/$s-rigid.csv"
  for p in 100 300; do
    "$rig" static --tyre "$top/tyres/forestry_600_55_26.5_${p}kPa.tir" --soil "$top/soils/$s.soil" \
      --loads $loads --no-png --quiet -o "$out/$s-${p}kPa.csv"
  done
done

# columns of skog-rig static --soil: 1 load, 4 sinkage, 5 rut, 11 rigid_sinkage, 12 bekker_z0
plot() { # title, then the plot commands for soil $s
  for s in $soils; do
    printf "set title '%s'\n" "$s"
    printf "$2\n" | sed "s/SOIL/$s/g"
  done
}
cd "$out"
{
  echo "set terminal pngcairo size 1200,420 noenhanced; set output 'soil-rigid-wheel.png'"
  echo "set datafile separator ','; set datafile commentschars '#'"
  echo "set multiplot layout 1,3 title 'A rigid wheel at rest (r 0.667 m, b 0.6 m) on soil: sinkage against load'"
  echo "set xlabel 'load [kN]'; set ylabel 'sinkage [mm]'; set grid; set key bottom right"
  plot rigid "plot 'SOIL-rigid.csv' every ::2 using (\$1/1000):(\$4*1000) with points pt 7 lc rgb '#8b4513' title 'model', \
'' every ::2 using (\$1/1000):(\$11*1000) with lines lw 2 lc rgb 'black' title 'quadrature of sigma', \
'' every ::2 using (\$1/1000):(\$12*1000) with lines dt 2 lw 2 lc rgb 'gray40' title 'Bekker z0 (towed)'"
  echo "unset multiplot"
} | gnuplot
{
  echo "set terminal pngcairo size 1200,420 noenhanced; set output 'soil-pressure.png'"
  echo "set datafile separator ','; set datafile commentschars '#'"
  echo "set multiplot layout 1,3 title 'The 100 and 300 kPa tyres at rest on soil: sinkage and rut against load'"
  echo "set xlabel 'load [kN]'; set ylabel 'sinkage, rut [mm]'; set grid; set key bottom right"
  plot pressure "plot 'SOIL-100kPa.csv' every ::2 using (\$1/1000):(\$4*1000) with linespoints pt 7 lw 2 lc rgb '#2060c0' title '100 kPa sinkage', \
'' every ::2 using (\$1/1000):(\$5*1000) with lines dt 2 lw 2 lc rgb '#2060c0' title '100 kPa rut', \
'SOIL-300kPa.csv' every ::2 using (\$1/1000):(\$4*1000) with linespoints pt 5 lw 2 lc rgb '#c03030' title '300 kPa sinkage', \
'' every ::2 using (\$1/1000):(\$5*1000) with lines dt 2 lw 2 lc rgb '#c03030' title '300 kPa rut', \
'SOIL-rigid.csv' every ::2 using (\$1/1000):(\$4*1000) with lines dt 3 lw 2 lc rgb 'black' title 'rigid wheel'"
  echo "unset multiplot"
} | gnuplot
echo "wrote $out/soil-rigid-wheel.png and $out/soil-pressure.png"
