// Fuzz target: the JSON files `vsing report DIR` reads in C++ (manifest.json through manifest_outputs(),
// summary.json through run_report_markdown()), as cmd_report.cpp reads them: a parse failure, an
// InputError or a json type error (which cmd_report turns into an InputError naming summary.json) is a
// correct answer; anything else is a bug.
#include <nlohmann/json.hpp>

#include "fuzz_util.h"
#include "run_report.h"
#include "vsing/core/types.h"
#include "vsing/io/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json j = nlohmann::json::parse(vsing::fuzz::text(data, size), nullptr, false);
  if (j.is_discarded()) return 0;
  nlohmann::json manifest = nlohmann::json::object();
  try {
    for (const auto& e : vsing::manifest_outputs(j, "manifest.json")) (void)vsing::app::figure_caption(e.path, e.description);
    manifest = j;  // a manifest the reader accepted is what the report then uses
  } catch (const vsing::Error&) {
  }
  try {
    // The same bytes as summary.json, with the manifest (when accepted) or an empty one.
    (void)vsing::app::run_report_markdown("/nonexistent-vsing-fuzz-dir", j.is_object() ? j : nlohmann::json::object(), manifest);
  } catch (const nlohmann::json::exception&) {
  } catch (const vsing::Error&) {
  }
  return 0;
}
