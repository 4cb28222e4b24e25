// The streams behind InstanceSource (see instance_streams.hpp): exhaustive
// trees and graphs, one instance per tuple for the families, a file, and the
// selection of one position by `index=`.
#include "instance_streams.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "mrdfs/generators/rooted_graphs.hpp"
#include "mrdfs/generators/rooted_trees.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

using BigCount = boost::multiprecision::cpp_int;

namespace {

// Trees level by level: for e = first..last, Beyer–Hedetniemi order within e.
class TreeStream : public SpecStream {
 public:
  explicit TreeStream(Range edges) : edges_(edges), level_(edges.first) {}

  bool next(Instance& out) override {
    if (!step()) return false;
    out.family = "trees";
    out.size = level_;
    out.name = "trees:e=" + std::to_string(level_) + ",index=" + std::to_string(position_);
    out.graph = current_->tree();
    return true;
  }
  bool skip() override { return step(); }
  std::vector<InstanceClassCount> classes() const override {
    std::vector<InstanceClassCount> out;
    for (std::uint64_t e = edges_.first; e <= edges_.last; ++e)
      out.push_back({"trees", static_cast<std::size_t>(e), exact_rooted_tree_count(static_cast<std::size_t>(e))});
    return out;
  }

 private:
  bool step() {
    for (;;) {
      if (level_ > edges_.last) return false;
      if (!current_) {
        current_.emplace(static_cast<std::size_t>(level_));
        position_ = 0;
        return true;
      }
      if (current_->advance()) {
        ++position_;
        return true;
      }
      current_.reset();
      ++level_;
    }
  }

  Range edges_;
  std::uint64_t level_;
  std::optional<RootedTreeEnumerator> current_;
  std::uint64_t position_ = 0;
};

// Rooted graphs for n = first..last, filtered; a name gives the position in
// the unfiltered order of its n, so it does not depend on the filters.
class GraphStream : public SpecStream {
 public:
  GraphStream(Range vertices, GraphFilter filter)
      : vertices_(vertices), filter_(filter), level_(vertices.first) {}

  bool next(Instance& out) override {
    if (!step()) return false;
    out.family = "graphs";
    out.size = level_;
    out.name = "graphs:n=" + std::to_string(level_) + ",index=" + std::to_string(position_);
    out.graph = current_->rooted_graph();
    return true;
  }
  bool skip() override { return step(); }
  std::vector<InstanceClassCount> classes() const override {
    std::vector<InstanceClassCount> out;
    for (std::uint64_t n = vertices_.first; n <= vertices_.last; ++n)
      out.push_back({"graphs", static_cast<std::size_t>(n), rooted_graph_count(static_cast<std::size_t>(n), filter_)});
    return out;
  }

 private:
  bool step() {
    for (;;) {
      if (level_ > vertices_.last) return false;
      if (!current_) {
        current_.emplace(static_cast<std::size_t>(level_));
        position_ = static_cast<std::uint64_t>(-1);  // the first advance makes it 0
        judged_ = false;  // graph numbers start again at 0
      }
      if (!current_->advance()) {
        current_.reset();
        ++level_;
        continue;
      }
      ++position_;
      if (!judged_ || current_->graph_number() != judged_graph_) {
        judged_graph_ = current_->graph_number();
        judged_ = true;
        accepted_ = filter_.accepts(current_->connected_graph());
      }
      if (accepted_) return true;
    }
  }

  Range vertices_;
  GraphFilter filter_;
  std::uint64_t level_;
  std::optional<RootedGraphEnumerator> current_;
  std::uint64_t position_ = 0;
  // The filter's verdict on the current connected graph, shared by its roots.
  std::uint64_t judged_graph_ = 0;
  bool judged_ = false;
  bool accepted_ = false;
};

// One instance per parameter tuple and seed: tuples by size, then by their
// values in table order; seeds innermost.
class FamilyStream : public SpecStream {
 public:
  FamilyStream(const FamilyInfo& family, std::vector<std::vector<std::uint64_t>> tuples,
               std::size_t seed_parameter, Range seeds)
      : family_(family), tuples_(std::move(tuples)), seed_parameter_(seed_parameter), seeds_(seeds) {}

  bool next(Instance& out) override {
    if (!step()) return false;
    const std::vector<std::uint64_t>& values = tuples_[tuple_];
    out.family = std::string(family_.name);
    out.size = static_cast<std::size_t>(family_.size(values));
    out.name = std::string(family_.name) + ":";
    for (std::size_t i = 0; i < values.size(); ++i)
      out.name += (i == 0 ? "" : ",") + std::string(family_.parameters[i].name) + "=" +
                  std::to_string(values[i]);
    out.graph = family_.build(values);
    return true;
  }
  bool skip() override { return step(); }
  std::vector<InstanceClassCount> classes() const override {
    std::vector<InstanceClassCount> out;  // the tuples are sorted by size
    for (const std::vector<std::uint64_t>& tuple : tuples_) {
      const auto size = static_cast<std::size_t>(family_.size(tuple));
      if (out.empty() || out.back().size != size) out.push_back({std::string(family_.name), size, 0});
      out.back().count += seed_count();
    }
    return out;
  }

 private:
  bool step() {
    if (!started_) {
      started_ = true;
      if (tuples_.empty()) return false;
      set_seed(seeds_.first);
      return true;
    }
    if (tuple_ >= tuples_.size()) return false;
    if (has_seed() && tuples_[tuple_][seed_parameter_] < seeds_.last) {
      set_seed(tuples_[tuple_][seed_parameter_] + 1);
      return true;
    }
    if (++tuple_ >= tuples_.size()) return false;
    set_seed(seeds_.first);
    return true;
  }
  bool has_seed() const { return seed_parameter_ < family_.parameters.size(); }
  BigCount seed_count() const { return BigCount(seeds_.last) - seeds_.first + 1; }
  void set_seed(std::uint64_t seed) {
    if (has_seed()) tuples_[tuple_][seed_parameter_] = seed;
  }

  const FamilyInfo& family_;
  std::vector<std::vector<std::uint64_t>> tuples_;
  std::size_t seed_parameter_;
  Range seeds_;
  std::size_t tuple_ = 0;
  bool started_ = false;
};

class FileStream : public SpecStream {
 public:
  explicit FileStream(Instance instance) : instance_(std::move(instance)) {}
  bool next(Instance& out) override {
    if (done_) return false;
    done_ = true;
    out = instance_;
    return true;
  }
  bool skip() override { return !std::exchange(done_, true); }
  std::vector<InstanceClassCount> classes() const override {
    return {{instance_.family, instance_.size, 1}};
  }

 private:
  Instance instance_;
  bool done_ = false;
};

class IndexStream : public SpecStream {
 public:
  IndexStream(std::unique_ptr<SpecStream> all, std::uint64_t index)
      : all_(std::move(all)), index_(index) {}
  bool next(Instance& out) override { return reach() && all_->next(out); }
  bool skip() override { return reach() && all_->skip(); }
  // The class of the one instance chosen.
  std::vector<InstanceClassCount> classes() const override {
    BigCount before = 0;
    for (InstanceClassCount& c : all_->classes()) {
      if (index_ < before + c.count) return {{c.family, c.size, 1}};
      before += c.count;
    }
    return {};
  }

 private:
  // Skips to the chosen position once; afterwards nothing more comes.
  bool reach() {
    if (reached_) return false;
    reached_ = true;
    for (std::uint64_t i = 0; i < index_; ++i)
      if (!all_->skip()) return false;
    return true;
  }

  std::unique_ptr<SpecStream> all_;
  std::uint64_t index_;
  bool reached_ = false;
};

constexpr std::uint64_t kMaxTuples = 1'000'000;

}  // namespace

BigCount SpecStream::count() const {
  BigCount total = 0;
  for (const InstanceClassCount& c : classes()) total += c.count;
  return total;
}

std::unique_ptr<SpecStream> open_trees(const ParsedSpec& spec) {
  return std::make_unique<TreeStream>(spec.values[0]);
}

std::unique_ptr<SpecStream> open_graphs(const ParsedSpec& spec) {
  // Flags in table order: bipartite, nonbipartite, nontree.
  GraphFilter filter;
  filter.min_edges = spec.values[1].first;
  filter.max_edges = spec.values[1].last;
  if (spec.flags[0] && spec.flags[1])
    spec_error(spec.text, "bipartite and nonbipartite exclude each other", "at most one of them");
  if (spec.flags[0]) filter.bipartiteness = GraphFilter::Bipartiteness::bipartite;
  if (spec.flags[1]) filter.bipartiteness = GraphFilter::Bipartiteness::nonbipartite;
  filter.not_tree = spec.flags[2];
  return std::make_unique<GraphStream>(spec.values[0], filter);
}

std::unique_ptr<SpecStream> open_family(const ParsedSpec& spec) {
  const FamilyInfo& family = *spec.family;
  const std::size_t parameters = family.parameters.size();
  std::size_t seed_parameter = parameters;
  Range seeds{0, 0};
  std::uint64_t combinations = 1;
  for (std::size_t i = 0; i < parameters; ++i) {
    if (family.parameters[i].is_seed) {
      seed_parameter = i;
      seeds = spec.values[i];
    } else if (spec.values[i].size() > kMaxTuples / combinations) {
      spec_error(spec.text, "the ranges give more than " + std::to_string(kMaxTuples) + " parameter combinations",
                 "smaller ranges");
    } else {
      combinations *= spec.values[i].size();
    }
  }
  // The cartesian product of the ranges, each tuple checked.
  std::vector<std::vector<std::uint64_t>> tuples;
  tuples.reserve(combinations);
  std::vector<std::uint64_t> values(parameters);
  for (std::size_t i = 0; i < parameters; ++i) values[i] = spec.values[i].first;
  const bool several = combinations > 1;
  for (std::uint64_t made = 0; made < combinations; ++made) {
    if (const std::string problem = family.check ? family.check(values) : std::string();
        !problem.empty()) {
      std::string tuple;
      for (std::size_t i = 0; i < parameters; ++i)
        if (!family.parameters[i].is_seed)
          tuple += (tuple.empty() ? "" : ",") + std::string(family.parameters[i].name) + "=" +
                   std::to_string(values[i]);
      throw InputError(spec.text + ": " + (several ? "at " + tuple + ": " : std::string()) + problem);
    }
    tuples.push_back(values);
    for (std::size_t i = parameters; i-- > 0;) {  // odometer, last parameter fastest
      if (i == seed_parameter) continue;
      if (values[i] < spec.values[i].last) {
        ++values[i];
        break;
      }
      values[i] = spec.values[i].first;
    }
  }
  std::stable_sort(tuples.begin(), tuples.end(), [&family](const auto& a, const auto& b) {
    return family.size(a) < family.size(b);
  });
  return std::make_unique<FamilyStream>(family, std::move(tuples), seed_parameter, seeds);
}

std::unique_ptr<SpecStream> open_file(const ParsedSpec& spec) {
  Instance instance;
  instance.family = "file";
  instance.name = spec.text;
  instance.graph = read_graph_file(spec.path);
  instance.size = instance.graph.is_tree() ? instance.graph.edge_count() : instance.graph.vertex_count();
  return std::make_unique<FileStream>(std::move(instance));
}

std::unique_ptr<SpecStream> select_index(std::unique_ptr<SpecStream> all, std::uint64_t index,
                                         const std::string& spec) {
  const BigCount count = all->count();
  if (index >= count)
    spec_error(spec, "index " + std::to_string(index) + " is past the end: the rest of the spec names " +
                         count.str() + " instance" + (count == 1 ? "" : "s"),
               count == 0 ? std::string("a spec that names some instance")
                          : "index in 0.." + BigCount(count - 1).str());
  return std::make_unique<IndexStream>(std::move(all), index);
}

}  // namespace mrdfs::generators
