# Fig. 9 of Brass, Cabrera-Mora, Gasparri, Xiao, "Multi-Robot Tree and Graph Exploration":
#   Exploration time for increasing number of robots in a tree with a fixed configuration (N-ary tree with N=7 and r=5).
# Written by `mrdfs reproduce fig9 --seed 1 --trees 100 --nary-runs 10 --policy random
#   --max-edges 2000 --points 20 --long-branches 3 --wide-radius 3`; the data is fig9.csv,
# one line per point (docs/reproduction.md). Redraw from this directory with
#   gnuplot fig9.gp        (writes fig9.png and fig9.svg)
if (!exists("data")) data = "fig9.csv"
if (!exists("out")) out = "fig9"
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
    set terminal pngcairo size 1000,700 enhanced font "Sans,12"
  } else {
    set terminal svg size 1000,700 dynamic enhanced font "Sans,12" background rgb "white"
  }
  set output out.".".format
  set title "Fig. 9: MR-DFS on the full 7-ary tree of radius 5 (e = 19607)\nmean of 10 tie-break seeds per point" font ",14"
  set xlabel "robots k"
  set ylabel "exploration time t_c (time steps)"
  set xrange [0.5:15.5]
  set xtics 1
  set yrange [0:*]
  set key top right box opaque
  plot data using "k":"single_robot_dfs" with lines ls 4 title "single-robot DFS 2e", \
       data using "k":"theorem2_mean" with linespoints ls 3 pt 5 ps 0.6 title "Theorem 2 bound", \
       data using "k":"t_c_mean":"t_c_min":"t_c_max" with yerrorlines ls 1 title "MR-DFS t_c (mean; bars: min to max)", \
       data using "k":"lower_bound_mean" with linespoints ls 2 pt 4 ps 0.6 title "lower bound max(2e/k, 2r)"
  set output
}
