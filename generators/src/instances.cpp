// InstanceSource: the specs' streams one after another; single_instance: a
// spec that must name exactly one graph (docs/instances.md).
#include "mrdfs/generators/instances.hpp"

#include <limits>

#include "instance_streams.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

InstanceSource::InstanceSource() = default;
InstanceSource::InstanceSource(InstanceSource&&) noexcept = default;
InstanceSource& InstanceSource::operator=(InstanceSource&&) noexcept = default;
InstanceSource::~InstanceSource() = default;

InstanceSource InstanceSource::parse(const std::vector<std::string>& specs) {
  InstanceSource source;
  for (const std::string& text : specs) {
    const ParsedSpec spec = parse_spec(text);
    std::unique_ptr<SpecStream> stream = spec.family->open(spec);
    if (spec.index) stream = select_index(std::move(stream), *spec.index, spec.text);
    source.streams_.push_back(std::move(stream));
  }
  return source;
}

bool InstanceSource::next(Instance& out) {
  for (; current_ < streams_.size(); ++current_)
    if (streams_[current_]->next(out)) return true;
  return false;
}

boost::multiprecision::cpp_int InstanceSource::exact_count() const {
  boost::multiprecision::cpp_int total = 0;
  for (const auto& stream : streams_) total += stream->count();
  return total;
}

std::vector<InstanceClassCount> InstanceSource::classes() const {
  std::vector<InstanceClassCount> out;
  for (const auto& stream : streams_)
    for (InstanceClassCount& c : stream->classes()) out.push_back(std::move(c));
  return out;
}

std::optional<std::uint64_t> InstanceSource::count() const {
  const boost::multiprecision::cpp_int total = exact_count();
  if (total > std::numeric_limits<std::uint64_t>::max()) return std::nullopt;
  return static_cast<std::uint64_t>(total);
}

Graph single_instance(const std::string& spec) {
  InstanceSource source = InstanceSource::parse({spec});
  Instance first, second;
  if (!source.next(first))
    throw InputError(spec + ": names no instance (expected a spec naming exactly one)");
  if (source.next(second))
    throw InputError(spec + ": names more than one instance (" + first.name + ", " + second.name +
                     ", ...; expected exactly one: give single values or index=I)");
  return std::move(first.graph);
}

}  // namespace mrdfs::generators
