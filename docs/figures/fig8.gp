# Fig. 8 of Brass, Cabrera-Mora, Gasparri, Xiao, "Multi-Robot Tree and Graph Exploration":
#   Comparison between upper bound (straight line) and exploration time (dashed line) on N-ary trees of increasing radius and different number of robots. Subfigures from top to bottom respectively show the curves for N=2, N=3 and N=5.
# Written by `mrdfs reproduce fig8 --seed 1 --trees 100 --nary-runs 10 --policy random
#   --max-edges 2000 --points 20 --long-branches 3 --wide-radius 3`; the data is fig8.csv,
# one line per point (docs/reproduction.md). Redraw from this directory with
#   gnuplot fig8.gp        (writes fig8.png and fig8.svg)
if (!exists("data")) data = "fig8.csv"
if (!exists("out")) out = "fig8"
set datafile separator ","
set datafile columnheaders
set grid
set style line 1 lc rgb '#1f4e9c' lw 2.5 pt 7 ps 0.7
set style line 2 lc rgb '#2a9d3a' lw 2 dt 2
set style line 3 lc rgb '#c0392b' lw 2
set style line 4 lc rgb '#7f7f7f' lw 2 dt 4
set style line 5 lc rgb '#e67e22' lw 2.5 dt 3
do for [format in "png svg"] {
  if (format eq "png") {
    set terminal pngcairo size 1100,1500 enhanced font "Sans,12"
  } else {
    set terminal svg size 1100,1500 dynamic enhanced font "Sans,12" background rgb "white"
  }
  set output out.".".format
  set multiplot layout 3,1 title "Fig. 8: MR-DFS on full N-ary trees, Theorem 2's bound (solid) and exploration time (dashed)" font ",15"
  set xlabel "radius r (edges from the root to every leaf)"
  set ylabel "exploration time t_c (time steps)"
  set logscale y
  set format y "10^{%T}"
  set key outside right top box
  colours = "#1f4e9c #c0392b #2a9d3a #8e44ad #e67e22"
  do for [i = 1:3] {
    n = int(word("2 3 5", i))
    set title sprintf("N = %d", n)
    set xrange [0.5:*]
    plot for [k = 2:6] data using (column("N") == n && column("k") == k ? column("radius_parameter") : NaN):(column("theorem2_mean")) with lines lw 2 dt 1 lc rgb word(colours, k - 1) title sprintf("k = %d: Theorem 2", k), \
         for [k = 2:6] data using (column("N") == n && column("k") == k ? column("radius_parameter") : NaN):(column("t_c_mean")) with linespoints lw 2 dt 2 pt 7 ps 0.6 lc rgb word(colours, k - 1) title sprintf("k = %d: t_c", k)
  }
  unset multiplot
  unset logscale y
  set format y
  set output
}
