# Fig. 7 of Brass, Cabrera-Mora, Gasparri, Xiao, "Multi-Robot Tree and Graph Exploration":
#   Comparison of exploration times and bounds of exploration on wide trees of increasing number of vertices using a) 2, b) 3, c) 5, and d) 20 robots.
# Written by `mrdfs reproduce fig7 --seed 1 --trees 100 --nary-runs 10 --policy random
#   --max-edges 2000 --points 20 --long-branches 3 --wide-radius 3`; the data is fig7.csv,
# one line per point (docs/reproduction.md). Redraw from this directory with
#   gnuplot fig7.gp        (writes fig7.png and fig7.svg)
if (!exists("data")) data = "fig7.csv"
if (!exists("out")) out = "fig7"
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
    set terminal pngcairo size 1400,1000 enhanced font "Sans,12"
  } else {
    set terminal svg size 1400,1000 dynamic enhanced font "Sans,12" background rgb "white"
  }
  set output out.".".format
  set multiplot layout 2,2 title "Fig. 7: MR-DFS on wide trees (radius 3), mean of 100 random trees per e\nTheorem 2 bound: min(2e, 2e/k + (2/k) C(k+r, k-1)); bounds are means over the trees" font ",14"
  set xlabel "edges e"
  set ylabel "exploration time t_c (time steps)"
  set xrange [0:*]
  set yrange [0:*]
  set key top left box opaque
  do for [i = 1:4] {
    k = int(word("2 3 5 20", i))
    set title sprintf("%s) k = %d robots", word("a b c d", i), k)
    plot data using (column("k") == k ? column("edges") : NaN):(column("theorem2_mean")) with lines ls 3 title "Theorem 2 bound", \
         data using (column("k") == k ? column("edges") : NaN):(column("single_robot_dfs")) with lines ls 4 title "single-robot DFS 2e", \
         data using (column("k") == k ? column("edges") : NaN):(column("t_c_mean")) with linespoints ls 1 title "MR-DFS t_c (mean)", \
         data using (column("k") == k ? column("edges") : NaN):(column("lower_bound_mean")) with lines ls 2 title "lower bound max(2e/k, 2r)"
  }
  unset multiplot
  set output
}
