// A user's program against the installed package (CMakeLists.txt sets no C++
// standard): sweeps the rooted trees with up to 2 edges, one robot, for two
// claims of the paper, writes the report as JSON, and writes the HTML page of
// that report, whose refuted claim is animated. Prints one line the test
// install.consumer checks.
#include <iostream>
#include <memory>
#include <string>

#include "mrdfs/report/report.hpp"
#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/findings/counterexample.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/html/page.hpp"
#include "mrdfs/properties/registry.hpp"

int main() {
  const std::vector<std::string> specs = {"trees:e=1..2"};
  const auto claims = mrdfs::properties::parse_claims("lemma3-statement,termination");
  const auto properties = mrdfs::properties::properties_of(claims);
  auto source = std::make_shared<mrdfs::generators::InstanceSource>(mrdfs::generators::InstanceSource::parse(specs));
  const mrdfs::checker::InstanceFeed feed = [source](mrdfs::checker::SweepInstance& out) {
    mrdfs::generators::Instance instance{"", 0, "", mrdfs::Graph::from_edges(1, {})};
    if (!source->next(instance)) return false;
    out.family = instance.family;
    out.size = instance.size;
    out.name = instance.name;
    out.graph = instance.graph;
    return true;
  };
  mrdfs::checker::SweepOptions options;
  options.robots = {1};
  const mrdfs::checker::SweepReport report = mrdfs::checker::sweep(feed, properties, options);
  const nlohmann::json json = mrdfs::checker::report_json(report, mrdfs::properties::labels_of(claims), specs);
  const std::string page = mrdfs::html::report_page({{json, "consumer.json"}, {}, "consumer"});
  const nlohmann::json& counterexample = json["claims"][0]["smallest_counterexample"];
  const mrdfs::findings::CounterexampleTrace trace = mrdfs::findings::counterexample_trace(counterexample, "lemma3-statement");
  std::cout << "consumer: lemma3-statement " << json["claims"][0]["verdict"].get<std::string>() << " on "
            << counterexample["instance"].get<std::string>() << ", its trace " << trace.trace.steps.size()
            << " step lines; the page " << (page.find("id=\"cx-lemma3-statement\"") != std::string::npos ? "animates" : "lacks")
            << " it\n";
  return 0;
}
