// The experiments of Section V of Brass, Cabrera-Mora, Gasparri, Xiao,
// "Multi-Robot Tree and Graph Exploration" (see section5.hpp).
//
// The paper's figures, by their captions:
//  - Fig. 6: long trees of growing e, k = 2, 3, 5, 20 (panels a-d); the mean
//    exploration time of 100 random trees per e, the lower bound max(2e/k, 2r)
//    and Theorem 2's bound.
//  - Fig. 7: the same on wide trees.
//  - Fig. 8: full N-ary trees, N = 2, 3, 5 (top to bottom), of growing radius,
//    k = 2..6: Theorem 2's bound (solid) and the exploration time (dashed).
//  - Fig. 9: the full 7-ary tree of radius 5, k = 1..15.
//  - Fig. 10: k = 2 on long (left) and wide (right) trees of growing e: the
//    exploration time against Theorem 3's bound e + r.
// The paper names neither the sizes nor the shape parameters of its trees;
// the defaults here are ours (docs/reproduction.md). Every run is one
// execution of the reference model (canonical rules) under a seeded policy;
// the seeds of a tree and of its run derive from the base seed, the family,
// e and the tree's number, so a figure does not depend on the thread count.
#include "mrdfs/experiments/section5.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <ostream>
#include <thread>

#include "mrdfs/generators/families.hpp"
#include "mrdfs/model/bounds.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/simulate.hpp"

namespace mrdfs::experiments {

namespace {

constexpr int kFigures[] = {6, 7, 8, 9, 10};

constexpr std::string_view kColumns[] = {
    "figure",          "panel",         "family",         "N",
    "radius_parameter", "k",            "edges",          "runs",
    "radius_mean",     "t_c_mean",      "t_c_min",        "t_c_max",
    "lower_bound_mean", "theorem2_mean", "theorem3_mean", "single_robot_dfs",
    "reduction_mean",  "below_lower_bound", "above_theorem2", "above_theorem3",
    "incomplete"};

// The robots of the panels of Figs. 6 and 7.
constexpr std::size_t kPanelRobots[] = {2, 3, 5, 20};

// Fig. 8: N and the largest radius drawn (about 10^4 edges each).
struct NaryPanel {
  std::size_t children, max_radius;
};
constexpr NaryPanel kNaryPanels[] = {{2, 12}, {3, 8}, {5, 6}};

// Returns the splitmix64 successor of x: a bijective 64-bit mix.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Returns the seed of run `index` on the trees of `kind` of size `size` (e,
// or N·1000 + r for an N-ary tree): one seed names the tree and its run.
std::uint64_t derive_seed(std::uint64_t base, TreeKind kind, std::uint64_t size, std::uint64_t index) {
  return mix(mix(mix(mix(base) ^ static_cast<std::uint64_t>(kind)) ^ size) ^ index);
}

std::string_view kind_name(TreeKind kind) {
  switch (kind) {
    case TreeKind::long_tree: return "long";
    case TreeKind::wide_tree: return "wide";
    case TreeKind::nary: return "nary";
  }
  return "?";
}

std::size_t nary_edges(std::size_t children, std::size_t radius) {
  std::size_t edges = 0, level = 1;
  for (std::size_t depth = 1; depth <= radius; ++depth) {
    level *= children;
    edges += level;
  }
  return edges;
}

std::vector<std::size_t> edge_sizes(const Settings& s) {
  if (s.points == 0) throw InputError("--points 0: expected at least 1 point per curve");
  if (s.max_edges < s.points)
    throw InputError(fmt::format("--max-edges {}: expected at least --points ({}) edges", s.max_edges, s.points));
  std::vector<std::size_t> sizes;
  for (std::size_t j = 1; j <= s.points; ++j) sizes.push_back(s.max_edges * j / s.points);
  return sizes;
}

// Checks that every tree of `kind` with the sizes given can be generated.
void check_random_family(TreeKind kind, const std::vector<std::size_t>& sizes, const Settings& s) {
  if (kind == TreeKind::long_tree) {
    if (s.long_branches < 1 || s.long_branches > 254)
      throw InputError(fmt::format("--long-branches {}: expected 1..254", s.long_branches));
    if (sizes.front() < s.long_branches)
      throw InputError(fmt::format("--long-branches {}: the smallest tree has only {} edges (raise --max-edges "
                                   "or lower --points)",
                                   s.long_branches, sizes.front()));
  } else {
    if (s.wide_radius < 1) throw InputError("--wide-radius 0: expected at least 1");
    if (sizes.back() > generators::wide_tree_capacity(s.wide_radius))
      throw InputError(fmt::format("--max-edges {}: a wide tree of radius {} holds at most {} edges", sizes.back(),
                                   s.wide_radius, generators::wide_tree_capacity(s.wide_radius)));
  }
  if (sizes.back() > 1'000'000) throw InputError(fmt::format("--max-edges {}: expected at most 1000000", sizes.back()));
}

void add_random_points(Figure& f, TreeKind kind, std::span<const std::size_t> robots, const Settings& s,
                       bool panel_by_kind) {
  std::vector<std::size_t> sizes = edge_sizes(s);
  check_random_family(kind, sizes, s);
  for (std::size_t k : robots) {
    for (std::size_t e : sizes) {
      Point p;
      p.panel = panel_by_kind ? std::string(kind_name(kind)) : fmt::format("k={}", k);
      p.kind = kind;
      p.radius_parameter = kind == TreeKind::long_tree ? s.long_branches : s.wide_radius;
      p.edges = e;
      p.robots = k;
      p.runs = s.trees;
      f.points.push_back(std::move(p));
    }
  }
}

Point nary_point(std::string panel, std::size_t children, std::size_t radius, std::size_t robots,
                 const Settings& s) {
  Point p;
  p.panel = std::move(panel);
  p.kind = TreeKind::nary;
  p.children = children;
  p.radius_parameter = radius;
  p.edges = nary_edges(children, radius);
  p.robots = robots;
  p.runs = s.nary_runs;
  return p;
}

// The seed and instance spec of run `index` of point p.
std::uint64_t run_seed(const Point& p, std::size_t index, const Settings& s) {
  std::uint64_t size = p.kind == TreeKind::nary ? p.children * 1000 + p.radius_parameter : p.edges;
  return derive_seed(s.seed, p.kind, size, index);
}

std::string instance_spec(const Point& p, std::uint64_t seed) {
  switch (p.kind) {
    case TreeKind::long_tree: return fmt::format("long:e={},branches={},seed={}", p.edges, p.radius_parameter, seed);
    case TreeKind::wide_tree: return fmt::format("wide:e={},radius={},seed={}", p.edges, p.radius_parameter, seed);
    case TreeKind::nary: return fmt::format("nary:N={},r={}", p.children, p.radius_parameter);
  }
  return {};
}

Graph make_tree(const Point& p, std::uint64_t seed) {
  switch (p.kind) {
    case TreeKind::long_tree: return generators::long_tree(p.edges, p.radius_parameter, seed);
    case TreeKind::wide_tree: return generators::wide_tree(p.edges, p.radius_parameter, seed);
    case TreeKind::nary: return generators::full_nary_tree(p.children, p.radius_parameter);
  }
  MRDFS_UNREACHABLE("unknown tree kind");
}

// The outcome of one run before averaging.
struct Outcome {
  std::size_t radius = 0;
  std::uint32_t exploration_time = 0;
  bool complete = false;
};

Outcome run_once(const Graph& tree, std::size_t robots, const std::string& policy_name, std::uint64_t seed) {
  Model model(tree, robots, Rules{});
  std::unique_ptr<Policy> policy = make_policy(policy_name, seed);
  MRDFS_INVARIANT(policy != nullptr, "the policy name was checked by plan_figure and run_figure");
  World world;
  // Theorem 1 bounds t_c by 2e on trees; the slack lets a violation show.
  const std::uint64_t max_steps = 4 * tree.edge_count() + 16;
  RunSummary summary = run_policy(model, *policy, max_steps, world);
  return Outcome{tree.radius(), summary.exploration_time, summary.complete};
}

// A unit of work: one tree (point group), run for the points that share it.
struct Task {
  std::vector<std::size_t> points;  // points with the same tree and run index, different k
  std::size_t index = 0;
};

}  // namespace

std::span<const int> figure_numbers() { return kFigures; }

std::span<const std::string_view> csv_columns() { return kColumns; }

std::vector<int> figures_named(const std::string& name) {
  if (name == "all") return std::vector<int>(std::begin(kFigures), std::end(kFigures));
  for (int number : kFigures)
    if (name == fmt::format("fig{}", number)) return {number};
  throw InputError(fmt::format("reproduce {}: unknown figure (expected fig6, fig7, fig8, fig9, fig10 or all)", name));
}

Figure plan_figure(int number, const Settings& s) {
  Figure f;
  f.number = number;
  f.name = fmt::format("fig{}", number);
  if (!make_policy(s.policy, 1)) throw InputError("--policy " + s.policy + ": expected first, random or homogeneous");
  if (s.trees == 0) throw InputError("--trees 0: expected at least 1 tree per point");
  if (s.nary_runs == 0) throw InputError("--nary-runs 0: expected at least 1 run per point");
  switch (number) {
    case 6:
      f.caption = "Comparison of exploration times and bounds of exploration on long trees of increasing number of "
                  "vertices using a) 2, b) 3, c) 5, and d) 20 robots.";
      add_random_points(f, TreeKind::long_tree, kPanelRobots, s, false);
      break;
    case 7:
      f.caption = "Comparison of exploration times and bounds of exploration on wide trees of increasing number of "
                  "vertices using a) 2, b) 3, c) 5, and d) 20 robots.";
      add_random_points(f, TreeKind::wide_tree, kPanelRobots, s, false);
      break;
    case 8:
      f.caption = "Comparison between upper bound (straight line) and exploration time (dashed line) on N-ary trees "
                  "of increasing radius and different number of robots. Subfigures from top to bottom respectively "
                  "show the curves for N=2, N=3 and N=5.";
      for (const NaryPanel& panel : kNaryPanels)
        for (std::size_t k = 2; k <= 6; ++k)
          for (std::size_t r = 1; r <= panel.max_radius; ++r)
            f.points.push_back(nary_point(fmt::format("N={}", panel.children), panel.children, r, k, s));
      break;
    case 9:
      f.caption = "Exploration time for increasing number of robots in a tree with a fixed configuration (N-ary tree "
                  "with N=7 and r=5).";
      for (std::size_t k = 1; k <= 15; ++k) f.points.push_back(nary_point("N=7 r=5", 7, 5, k, s));
      break;
    case 10: {
      f.caption = "Comparison between the exploration time and the upper bound defined in Theorem 3 on long (left) "
                  "and wide (right) trees of increasing number of edges using 2 robots.";
      constexpr std::size_t two[] = {2};
      add_random_points(f, TreeKind::long_tree, two, s, true);
      add_random_points(f, TreeKind::wide_tree, two, s, true);
      break;
    }
    default:
      throw InputError(fmt::format("fig{}: the paper's Section V has Figs. 6 to 10", number));
  }
  return f;
}

std::size_t run_count(const Figure& figure) {
  std::size_t n = 0;
  for (const Point& p : figure.points) n += p.runs;
  return n;
}

void run_figure(Figure& f, const Settings& s, bool keep_runs, std::atomic<std::size_t>& done) {
  if (!make_policy(s.policy, 1)) throw InputError("--policy " + s.policy + ": expected first, random or homogeneous");
  // Points that share a tree (same kind, parameters and size; they differ in
  // k only) share their tasks, so each tree is generated once.
  std::vector<Task> tasks;
  {
    std::vector<bool> grouped(f.points.size(), false);
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      if (grouped[i]) continue;
      std::vector<std::size_t> group;
      for (std::size_t j = i; j < f.points.size(); ++j) {
        const Point &a = f.points[i], &b = f.points[j];
        if (!grouped[j] && a.kind == b.kind && a.children == b.children && a.radius_parameter == b.radius_parameter &&
            a.edges == b.edges && a.runs == b.runs) {
          group.push_back(j);
          grouped[j] = true;
        }
      }
      for (std::size_t index = 0; index < f.points[i].runs; ++index) tasks.push_back(Task{group, index});
    }
  }
  // outcomes[point][index]
  std::vector<std::vector<Outcome>> outcomes(f.points.size());
  for (std::size_t i = 0; i < f.points.size(); ++i) outcomes[i].resize(f.points[i].runs);

  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t t = next++; t < tasks.size(); t = next++) {
      const Task& task = tasks[t];
      const Point& first = f.points[task.points.front()];
      const std::uint64_t seed = run_seed(first, task.index, s);
      const Graph tree = make_tree(first, seed);
      for (std::size_t i : task.points) {
        outcomes[i][task.index] = run_once(tree, f.points[i].robots, s.policy, seed);
        ++done;
      }
    }
  };
  const std::size_t threads = std::max<std::size_t>(1, std::min(s.jobs, tasks.size()));
  std::vector<std::thread> workers;
  for (std::size_t j = 1; j < threads; ++j) workers.emplace_back(work);
  work();
  for (std::thread& w : workers) w.join();

  f.runs.clear();
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    Point& p = f.points[i];
    const std::uint64_t e = p.edges, k = p.robots;
    double radius = 0, time = 0, lower = 0, theorem2 = 0, theorem3 = 0, reduction = 0;
    p.exploration_time_min = std::numeric_limits<std::uint32_t>::max();
    p.exploration_time_max = 0;
    p.below_lower_bound = p.above_theorem2 = p.above_theorem3 = p.incomplete = 0;
    for (std::size_t index = 0; index < p.runs; ++index) {
      const Outcome& o = outcomes[i][index];
      const std::uint64_t r = o.radius;
      // A run cut off at the step limit took more than 4e + 16 > 2e steps: it
      // breaks every upper bound, and its t_c is counted as the limit.
      const std::uint64_t t = o.complete ? o.exploration_time : 4 * e + 16;
      const Rational low = lower_bound(e, r, k, true);
      // Theorem 2's binomial only overflows 64 bits when (2/k)·C(k+r, k-1) is
      // far above 2e, so the minimum is then 2e.
      const Rational high = theorem2_bound(e, r, k).value_or(Rational{2 * e, 1});
      const Rational tc{t, 1};
      radius += static_cast<double>(r);
      time += static_cast<double>(t);
      lower += low.value();
      theorem2 += high.value();
      reduction += 1.0 - static_cast<double>(t) / static_cast<double>(2 * e);
      if (tc < low) ++p.below_lower_bound;
      if (high < tc) ++p.above_theorem2;
      if (k == 2) {
        theorem3 += static_cast<double>(theorem3_bound(e, r));
        if (theorem3_bound(e, r) < t) ++p.above_theorem3;
      }
      if (!o.complete) ++p.incomplete;
      const std::uint32_t t32 = static_cast<std::uint32_t>(std::min<std::uint64_t>(t, UINT32_MAX));
      p.exploration_time_min = std::min(p.exploration_time_min, t32);
      p.exploration_time_max = std::max(p.exploration_time_max, t32);
      if (keep_runs) {
        const std::uint64_t seed = run_seed(p, index, s);
        f.runs.push_back(Run{i, index, instance_spec(p, seed), seed, o.radius, t32});
      }
    }
    const double n = static_cast<double>(p.runs);
    p.radius_mean = radius / n;
    p.exploration_time_mean = time / n;
    p.lower_bound_mean = lower / n;
    p.theorem2_mean = theorem2 / n;
    p.theorem3_mean = theorem3 / n;
    p.reduction_mean = reduction / n;
  }
}

std::vector<BoundViolation> bound_violations(const Figure& figure) {
  std::vector<BoundViolation> out;
  for (std::size_t i = 0; i < figure.points.size(); ++i) {
    const Point& p = figure.points[i];
    auto add = [&](std::size_t runs, std::string_view bound) {
      if (runs != 0) out.push_back(BoundViolation{i, runs, bound});
    };
    add(p.below_lower_bound, "below the lower bound max(2e/k, 2r)");
    add(p.above_theorem2, "above Theorem 2's bound");
    add(p.above_theorem3, "above Theorem 3's bound e + r");
    add(p.incomplete, "not finished within 4e + 16 steps");
  }
  return out;
}

double two_robot_reduction(const Figure& figure, TreeKind kind) {
  double sum = 0, runs = 0;
  for (const Point& p : figure.points) {
    if (p.kind != kind || p.robots != 2) continue;
    sum += p.reduction_mean * static_cast<double>(p.runs);
    runs += static_cast<double>(p.runs);
  }
  return runs > 0 ? sum / runs : 0;
}

void write_csv(std::ostream& out, const Figure& f) {
  for (std::size_t c = 0; c < std::size(kColumns); ++c) out << (c ? "," : "") << kColumns[c];
  out << '\n';
  for (const Point& p : f.points) {
    // Theorem 3 is about two robots: its column is empty for other k.
    std::string theorem3 = p.robots == 2 ? fmt::format("{:.4f}", p.theorem3_mean) : std::string();
    out << fmt::format("{},{},{},{},{},{},{},{},{:.4f},{:.4f},{},{},{:.4f},{:.4f},{},{},{:.6f},{},{},{},{}\n", f.name,
                       p.panel, kind_name(p.kind), p.children, p.radius_parameter, p.robots, p.edges, p.runs,
                       p.radius_mean, p.exploration_time_mean, p.exploration_time_min, p.exploration_time_max,
                       p.lower_bound_mean, p.theorem2_mean, theorem3, 2 * p.edges, p.reduction_mean,
                       p.below_lower_bound, p.above_theorem2, p.above_theorem3, p.incomplete);
  }
}

void write_runs_csv(std::ostream& out, const Figure& f) {
  out << "figure,panel,k,edges,run,instance,policy_seed,radius,t_c\n";
  for (const Run& run : f.runs) {
    const Point& p = f.points[run.point];
    // The instance spec holds commas: it is quoted.
    out << fmt::format("{},{},{},{},{},\"{}\",{},{},{}\n", f.name, p.panel, p.robots, p.edges, run.index,
                       run.instance, run.policy_seed, run.radius, run.exploration_time);
  }
}

namespace {

// The style lines shared by the scripts: 1 t_c, 2 lower bound, 3 Theorem 2,
// 4 single-robot DFS, 5 Theorem 3.
constexpr const char* kStyles =
    "set style line 1 lc rgb '#1f4e9c' lw 2.5 pt 7 ps 0.7\n"
    "set style line 2 lc rgb '#2a9d3a' lw 2 dt 2\n"
    "set style line 3 lc rgb '#c0392b' lw 2\n"
    "set style line 4 lc rgb '#7f7f7f' lw 2 dt 4\n"
    "set style line 5 lc rgb '#e67e22' lw 2.5 dt 3\n";

// Returns gnuplot's "x if the row belongs to the panel, else NaN".
std::string column_in_panel(const std::string& condition, const std::string& x) {
  return fmt::format("({} ? column(\"{}\") : NaN)", condition, x);
}

std::string describe_trees(const Settings& s, TreeKind kind) {
  if (kind == TreeKind::long_tree)
    return fmt::format("long trees ({} branches), mean of {} random trees per e", s.long_branches, s.trees);
  if (kind == TreeKind::wide_tree)
    return fmt::format("wide trees (radius {}), mean of {} random trees per e", s.wide_radius, s.trees);
  return fmt::format("mean of {} tie-break seeds per point", s.nary_runs);
}

}  // namespace

void write_gnuplot_script(std::ostream& out, const Figure& f, const Settings& s) {
  int width = 1400, height = 1000;
  if (f.number == 8) width = 1100, height = 1500;
  if (f.number == 9) width = 1000, height = 700;
  if (f.number == 10) width = 1400, height = 1100;
  out << fmt::format(
      "# Fig. {0} of Brass, Cabrera-Mora, Gasparri, Xiao, \"Multi-Robot Tree and Graph Exploration\":\n"
      "#   {1}\n"
      "# Written by `mrdfs reproduce {2} --seed {3} --trees {4} --nary-runs {5} --policy {6}\n"
      "#   --max-edges {8} --points {9} --long-branches {10} --wide-radius {11}`; the data is {2}.csv,\n"
      "# one line per point (docs/reproduction.md). Redraw from this directory with\n"
      "#   gnuplot {2}.gp        (writes {2}.png and {2}.svg)\n"
      "if (!exists(\"data\")) data = \"{2}.csv\"\n"
      "if (!exists(\"out\")) out = \"{2}\"\n"
      "set datafile separator \",\"\n"
      "set datafile columnheaders\n"
      "set grid\n"
      "{7}",
      f.number, f.caption, f.name, s.seed, s.trees, s.nary_runs, s.policy, kStyles, s.max_edges, s.points,
      s.long_branches, s.wide_radius);
  out << "do for [format in \"png svg\"] {\n"
      << fmt::format("  if (format eq \"png\") {{\n"
                     "    set terminal pngcairo size {0},{1} enhanced font \"Sans,12\"\n"
                     "  }} else {{\n"
                     "    set terminal svg size {0},{1} dynamic enhanced font \"Sans,12\" background rgb \"white\"\n"
                     "  }}\n",
                     width, height)
      << "  set output out.\".\".format\n";
  const std::string t_c = "column(\"t_c_mean\")";
  switch (f.number) {
    case 6:
    case 7: {
      TreeKind kind = f.number == 6 ? TreeKind::long_tree : TreeKind::wide_tree;
      const std::string in_panel = "column(\"k\") == k";
      const std::string x = column_in_panel(in_panel, "edges");
      out << fmt::format("  set multiplot layout 2,2 title \"Fig. {}: MR-DFS on {}\\n"
                         "Theorem 2 bound: min(2e, 2e/k + (2/k) C(k+r, k-1)); bounds are means over the trees\" "
                         "font \",14\"\n",
                         f.number,
                         describe_trees(s, kind))
          << "  set xlabel \"edges e\"\n"
             "  set ylabel \"exploration time t_c (time steps)\"\n"
             "  set xrange [0:*]\n  set yrange [0:*]\n"
             "  set key top left box opaque\n"
             "  do for [i = 1:4] {\n"
             "    k = int(word(\"2 3 5 20\", i))\n"
             "    set title sprintf(\"%s) k = %d robots\", word(\"a b c d\", i), k)\n"
          << fmt::format("    plot data using {0}:(column(\"theorem2_mean\")) with lines ls 3 title \"Theorem 2 bound\", \\\n"
                         "         data using {0}:(column(\"single_robot_dfs\")) with lines ls 4 title \"single-robot DFS 2e\", \\\n"
                         "         data using {0}:({1}) with linespoints ls 1 title \"MR-DFS t_c (mean)\", \\\n"
                         "         data using {0}:(column(\"lower_bound_mean\")) with lines ls 2 title \"lower bound max(2e/k, 2r)\"\n",
                         x, t_c)
          << "  }\n  unset multiplot\n";
      break;
    }
    case 8: {
      const std::string in_panel = "column(\"N\") == n && column(\"k\") == k";
      const std::string x = column_in_panel(in_panel, "radius_parameter");
      out << "  set multiplot layout 3,1 title \"Fig. 8: MR-DFS on full N-ary trees, Theorem 2's bound (solid) and "
             "exploration time (dashed)\" font \",15\"\n"
             "  set xlabel \"radius r (edges from the root to every leaf)\"\n"
             "  set ylabel \"exploration time t_c (time steps)\"\n"
             "  set logscale y\n  set format y \"10^{%T}\"\n"
             "  set key outside right top box\n"
             "  colours = \"#1f4e9c #c0392b #2a9d3a #8e44ad #e67e22\"\n"
             "  do for [i = 1:3] {\n"
             "    n = int(word(\"2 3 5\", i))\n"
             "    set title sprintf(\"N = %d\", n)\n"
             "    set xrange [0.5:*]\n"
          << fmt::format("    plot for [k = 2:6] data using {0}:(column(\"theorem2_mean\")) with lines lw 2 dt 1 "
                         "lc rgb word(colours, k - 1) title sprintf(\"k = %d: Theorem 2\", k), \\\n"
                         "         for [k = 2:6] data using {0}:({1}) with linespoints lw 2 dt 2 pt 7 ps 0.6 "
                         "lc rgb word(colours, k - 1) title sprintf(\"k = %d: t_c\", k)\n",
                         x, t_c)
          << "  }\n  unset multiplot\n  unset logscale y\n  set format y\n";
      break;
    }
    case 9:
      out << fmt::format("  set title \"Fig. 9: MR-DFS on the full 7-ary tree of radius 5 (e = {})\\n{}\" font \",14\"\n",
                         f.points.empty() ? 0 : f.points.front().edges, describe_trees(s, TreeKind::nary))
          << "  set xlabel \"robots k\"\n"
             "  set ylabel \"exploration time t_c (time steps)\"\n"
             "  set xrange [0.5:15.5]\n  set xtics 1\n  set yrange [0:*]\n"
             "  set key top right box opaque\n"
             "  plot data using \"k\":\"single_robot_dfs\" with lines ls 4 title \"single-robot DFS 2e\", \\\n"
             "       data using \"k\":\"theorem2_mean\" with linespoints ls 3 pt 5 ps 0.6 title \"Theorem 2 bound\", \\\n"
             "       data using \"k\":\"t_c_mean\":\"t_c_min\":\"t_c_max\" with yerrorlines ls 1 title \"MR-DFS t_c (mean; bars: min to max)\", \\\n"
             "       data using \"k\":\"lower_bound_mean\" with linespoints ls 2 pt 4 ps 0.6 title \"lower bound max(2e/k, 2r)\"\n";
      break;
    case 10: {
      // The top row is the paper's Fig. 10. On wide trees t_c, e + r and the
      // lower bound differ by a few steps out of thousands, so the bottom row
      // draws those distances: how tight Theorem 3 and the lower bound are.
      const std::string in_panel = "strcol(\"family\") eq family";
      const std::string x = column_in_panel(in_panel, "edges");
      out << fmt::format("  set multiplot layout 2,2 title \"Fig. 10: two robots (k = 2) against Theorem 3's bound e + r, "
                         "mean of {} random trees per e\" font \",15\"\n",
                         s.trees)
          << "  set xlabel \"edges e\"\n"
             "  set xrange [0:*]\n"
             "  set key top left box opaque\n"
          << fmt::format("  do for [i = 1:2] {{\n"
                         "    family = word(\"long wide\", i)\n"
                         "    set title (i == 1 ? \"a) long trees ({0} branches)\" : \"b) wide trees (radius {1})\")\n",
                         s.long_branches, s.wide_radius)
          << "    set ylabel \"exploration time t_c (time steps)\"\n"
             "    set yrange [0:*]\n"
          << fmt::format("    plot data using {0}:(column(\"single_robot_dfs\")) with lines ls 4 title \"single-robot DFS 2e\", \\\n"
                         "         data using {0}:({1}) with linespoints ls 1 title \"MR-DFS t_c (mean)\", \\\n"
                         "         data using {0}:(column(\"theorem3_mean\")) with lines ls 5 title \"Theorem 3 bound e + r\", \\\n"
                         "         data using {0}:(column(\"lower_bound_mean\")) with lines ls 2 title \"lower bound max(e, 2r)\"\n",
                         x, t_c)
          << "  }\n"
          << fmt::format("  do for [i = 1:2] {{\n"
                         "    family = word(\"long wide\", i)\n"
                         "    set title (i == 1 ? \"c) long trees: distance of t_c to the bounds\" : "
                         "\"d) wide trees: distance of t_c to the bounds\")\n"
                         "    set ylabel \"distance (time steps)\"\n"
                         "    set yrange [0:*]\n"
                         "    set offsets 0, 0, graph 0.45, 0\n"
                         "    plot data using {0}:(column(\"theorem3_mean\") - {1}) with linespoints ls 5 pt 7 ps 0.6 "
                         "title \"(e + r) - t_c: slack of Theorem 3\", \\\n"
                         "         data using {0}:({1} - column(\"lower_bound_mean\")) with linespoints ls 2 pt 4 ps 0.6 "
                         "title \"t_c - max(e, 2r): above the lower bound\"\n"
                         "  }}\n",
                         x, t_c)
          << "  unset multiplot\n  set offsets 0, 0, 0, 0\n";
      break;
    }
    default:
      MRDFS_UNREACHABLE("a figure without a script");
  }
  out << "  set output\n}\n";
}

}  // namespace mrdfs::experiments
