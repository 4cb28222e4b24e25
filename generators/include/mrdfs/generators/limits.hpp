// Size limits shared by the generators. They keep a typo in a spec or a file
// (a vertex number 4000000000, a grid of 10^6 by 10^6) from allocating without
// bound; the model's own limits (degree at most 254) are checked by the model.
#pragma once

#include <cstddef>

namespace mrdfs::generators {

// The most vertices a family instance or a graph file may have.
inline constexpr std::size_t kMaxInstanceVertices = 1'000'000;

}  // namespace mrdfs::generators
