// Automorphism orbits by nauty's densenauty (see automorphism_orbits.hpp).
// nauty reports, for each vertex, the smallest vertex of its orbit; with
// getcanon off it computes only the group. The Debian library is built with
// thread-local workspace, so one call per thread at a time is safe.
#include "automorphism_orbits.hpp"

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

}  // namespace

std::vector<Vertex> orbit_representatives(std::size_t vertex_count, std::span<const Edge> edges) {
  MRDFS_INVARIANT(vertex_count >= 1 && vertex_count < static_cast<std::size_t>(NAUTY_INFINITY - 2),
                  "vertex count out of nauty's range");
  const int n = static_cast<int>(vertex_count);
  const int m = SETWORDSNEEDED(n);
  nauty_check(WORDSIZE, m, n, NAUTYVERSIONID);
  std::vector<graph> adjacency(static_cast<std::size_t>(m) * vertex_count, 0);
  for (const Edge& e : edges) {
    ADDONEEDGE(adjacency.data(), static_cast<int>(e.u), static_cast<int>(e.v), m);
  }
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
