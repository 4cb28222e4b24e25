# Fig. 10 of Brass, Cabrera-Mora, Gasparri, Xiao, "Multi-Robot Tree and Graph Exploration":
#   Comparison between the exploration time and the upper bound defined in Theorem 3 on long (left) and wide (right) trees of increasing number of edges using 2 robots.
# Written by `mrdfs reproduce fig10 --seed 1 --trees 100 --nary-runs 10 --policy random
#   --max-edges 2000 --points 20 --long-branches 3 --wide-radius 3`; the data is fig10.csv,
# one line per point (docs/reproduction.md). Redraw from this directory with
#   gnuplot fig10.gp        (writes fig10.png and fig10.svg)
if (!exists("data")) data = "fig10.csv"
if (!exists("out")) out = "fig10"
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
    set terminal pngcairo size 1400,1100 enhanced font "Sans,12"
  } else {
    set terminal svg size 1400,1100 dynamic enhanced font "Sans,12" background rgb "white"
  }
  set output out.".".format
  set multiplot layout 2,2 title "Fig. 10: two robots (k = 2) against Theorem 3's bound e + r, mean of 100 random trees per e" font ",15"
  set xlabel "edges e"
  set xrange [0:*]
  set key top left box opaque
  do for [i = 1:2] {
    family = word("long wide", i)
    set title (i == 1 ? "a) long trees (3 branches)" : "b) wide trees (radius 3)")
    set ylabel "exploration time t_c (time steps)"
    set yrange [0:*]
    plot data using (strcol("family") eq family ? column("edges") : NaN):(column("single_robot_dfs")) with lines ls 4 title "single-robot DFS 2e", \
         data using (strcol("family") eq family ? column("edges") : NaN):(column("t_c_mean")) with linespoints ls 1 title "MR-DFS t_c (mean)", \
         data using (strcol("family") eq family ? column("edges") : NaN):(column("theorem3_mean")) with lines ls 5 title "Theorem 3 bound e + r", \
         data using (strcol("family") eq family ? column("edges") : NaN):(column("lower_bound_mean")) with lines ls 2 title "lower bound max(e, 2r)"
  }
  do for [i = 1:2] {
    family = word("long wide", i)
    set title (i == 1 ? "c) long trees: distance of t_c to the bounds" : "d) wide trees: distance of t_c to the bounds")
    set ylabel "distance (time steps)"
    set yrange [0:*]
    set offsets 0, 0, graph 0.45, 0
    plot data using (strcol("family") eq family ? column("edges") : NaN):(column("theorem3_mean") - column("t_c_mean")) with linespoints ls 5 pt 7 ps 0.6 title "(e + r) - t_c: slack of Theorem 3", \
         data using (strcol("family") eq family ? column("edges") : NaN):(column("t_c_mean") - column("lower_bound_mean")) with linespoints ls 2 pt 4 ps 0.6 title "t_c - max(e, 2r): above the lower bound"
  }
  unset multiplot
  set offsets 0, 0, 0, 0
  set output
}
