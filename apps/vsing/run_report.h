// report.md of a `vsing run` output directory: the key numbers as the tables a paper would print and each
// figure with a one-sentence caption, built from the files the stages wrote (summary.json, manifest.json,
// cylinder/report.json), so `vsing run` and `vsing report DIR` give the same page.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace vsing::app {

/// The Markdown text. `summary` is summary.json, `manifest` manifest.json (its "outputs" give the figures
/// and their order); other files are read from `dir` when present. Missing stages are left out.
std::string run_report_markdown(const std::filesystem::path& dir, const nlohmann::json& summary, const nlohmann::json& manifest);

/// One-sentence caption of a figure of a run, from its path relative to the run directory
/// (e.g. "servo/eq19/v_classical.png"); `fallback` (the manifest description) when the file is unknown.
std::string figure_caption(const std::string& relative_path, const std::string& fallback);

}  // namespace vsing::app
