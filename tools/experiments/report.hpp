#pragma once
// Results: CSV (one row per run), markdown tables and SVG plots (means over the instances of one size).

#include <string>
#include <vector>

#include "run.hpp"

namespace artiplan::experiments {

std::string csv_header();
std::string csv_row(const RunRecord& record);
/// Reads a results.csv back (to redraw tables and plots without re-running); throws on a malformed row.
std::vector<RunRecord> read_csv(const std::string& path);

/// Markdown: for each series, mean time, expanded states and plan length against the optimum, per engine.
std::string markdown_report(const std::vector<RunRecord>& records, const std::vector<std::string>& engines,
                            const std::string& settings);

/// Writes the plots into `directory`; returns the file names written.
std::vector<std::string> write_plots(const std::vector<RunRecord>& records, const std::vector<std::string>& engines,
                                     const std::string& fig7_engine, const std::string& directory);

}  // namespace artiplan::experiments
