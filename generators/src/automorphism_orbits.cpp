// Automorphism orbits by nauty's densenauty (see automorphism_orbits.hpp).
// nauty reports, for each vertex, the smallest vertex of its orbit; with
// getcanon off it computes only the group. The Debian library is built with
// thread-local workspace, so one call per thread at a time is safe.
#include "automorphism_orbits.hpp"
#include "mrdfs/generators/automorphisms.hpp"

#include <nauty.h>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {
namespace {

// Frees nauty's thread-local workspace when its thread ends.
struct NautyWorkspace {
  bool used = false;
  ~NautyWorkspace() {
    nauty_freedyn();
    nautil_freedyn();
    naugraph_freedyn();
  }
};

// Returns the graph in nauty's dense form and its words per row (m).
std::vector<graph> nauty_graph(std::size_t vertex_count, std::span<const Edge> edges, int& m) {
  MRDFS_INVARIANT(vertex_count >= 1 && vertex_count < static_cast<std::size_t>(NAUTY_INFINITY - 2),
                  "vertex count out of nauty's range");
  const int n = static_cast<int>(vertex_count);
  m = SETWORDSNEEDED(n);
  nauty_check(WORDSIZE, m, n, NAUTYVERSIONID);
  std::vector<graph> adjacency(static_cast<std::size_t>(m) * vertex_count, 0);
  for (const Edge& e : edges) {
    ADDONEEDGE(adjacency.data(), static_cast<int>(e.u), static_cast<int>(e.v), m);
  }
  return adjacency;
}

}  // namespace

std::vector<Vertex> orbit_representatives(std::size_t vertex_count, std::span<const Edge> edges) {
  const int n = static_cast<int>(vertex_count);
  int m = 0;
  std::vector<graph> adjacency = nauty_graph(vertex_count, edges, m);
  std::vector<int> lab(vertex_count), ptn(vertex_count), orbits(vertex_count);
  DEFAULTOPTIONS_GRAPH(options);
  options.getcanon = FALSE;
  statsblk stats;
  // nauty keeps its workspace in thread-local buffers that it never frees by
  // itself (LeakSanitizer reports them at exit). They are reused from call to
  // call, so they are freed once, when the thread ends.
  thread_local NautyWorkspace workspace;
  workspace.used = true;
  densenauty(adjacency.data(), lab.data(), ptn.data(), orbits.data(), &options, &stats, m, n,
             nullptr);
  std::vector<Vertex> representatives;
  for (int v = 0; v < n; ++v)
    if (orbits[static_cast<std::size_t>(v)] == v) representatives.push_back(static_cast<Vertex>(v));
  return representatives;
}

}  // namespace mrdfs::generators

namespace mrdfs::generators {
namespace {

// The generators nauty reports, collected by its callback (one search per
// thread at a time, like the workspace).
thread_local std::vector<std::vector<Vertex>>* collected = nullptr;

void collect(int, int* perm, int*, int, int, int n) {
  std::vector<Vertex> map(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) map[static_cast<std::size_t>(v)] = static_cast<Vertex>(perm[v]);
  collected->push_back(std::move(map));
}

}  // namespace

std::vector<std::vector<Vertex>> root_fixing_automorphisms(const Graph& instance) {
  const std::size_t vertex_count = instance.vertex_count();
  const int n = static_cast<int>(vertex_count);
  int m = 0;
  std::vector<graph> adjacency = nauty_graph(vertex_count, instance.edges(), m);
  // The root alone in the first cell: automorphisms that fix it.
  std::vector<int> lab(vertex_count), ptn(vertex_count), orbits(vertex_count);
  lab[0] = static_cast<int>(instance.root());
  ptn[0] = 0;
  int at = 1;
  for (int v = 0; v < n; ++v)
    if (static_cast<Vertex>(v) != instance.root()) {
      lab[static_cast<std::size_t>(at)] = v;
      ptn[static_cast<std::size_t>(at)] = 1;
      ++at;
    }
  ptn[vertex_count - 1] = 0;
  DEFAULTOPTIONS_GRAPH(options);
  options.getcanon = FALSE;
  options.defaultptn = FALSE;
  options.userautomproc = collect;
  statsblk stats;
  thread_local NautyWorkspace workspace;
  workspace.used = true;
  std::vector<std::vector<Vertex>> generators;
  collected = &generators;
  densenauty(adjacency.data(), lab.data(), ptn.data(), orbits.data(), &options, &stats, m, n, nullptr);
  collected = nullptr;
  return generators;
}

}  // namespace mrdfs::generators
