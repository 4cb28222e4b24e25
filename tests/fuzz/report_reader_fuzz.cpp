// libFuzzer harness of the report reader (checker/report_reader.hpp): any
// bytes, read as a report in both modes, must either give a report or throw
// InputError, never crash, hang, or abort on an invariant. What is read is
// written again and read back, which must give the same JSON (the reader
// accepts only what report_json could have written). Seeds:
// tests/fuzz/corpus/report_reader/.
//
//   clang++ -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined ... (the
//   fuzz preset builds it with the checker and the model)
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mrdfs/report/report.hpp"
#include "mrdfs/report/report_reader.hpp"
#include "mrdfs/model/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (mrdfs::checker::ReportParts parts : {mrdfs::checker::ReportParts::rows, mrdfs::checker::ReportParts::all}) {
    try {
      mrdfs::checker::ReadReport read = mrdfs::checker::read_report_text(text, "fuzz.json", parts);
      if (parts != mrdfs::checker::ReportParts::all) continue;
      const nlohmann::json again = mrdfs::checker::report_json(read.report, read.labels(), read.specs);
      mrdfs::checker::ReadReport twice = mrdfs::checker::read_report(again, "again.json");
      if (mrdfs::checker::report_json(twice.report, twice.labels(), twice.specs) != again) __builtin_trap();
    } catch (const mrdfs::InputError&) {
    }
  }
  return 0;
}
