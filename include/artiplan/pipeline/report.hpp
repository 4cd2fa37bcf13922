#pragma once
// What a run of the loop leaves for a person and for other programs: the plans, the joint targets, the execution
// log, the storyboard and a summary, as named files (the caller decides where they go).

#include <string>
#include <vector>

#include "artiplan/pipeline/loop.hpp"

namespace artiplan::pipeline {

struct ReportFile {
  std::string name;  ///< "plan.txt", "plan-1.txt", "targets.json", "log.jsonl", "storyboard.svg", "summary.json"
  std::string text;
};

/// The files of a finished run (successful or aborted): plan[-N].txt and targets[-N].json per plan (N the
/// replan), log.jsonl (one JSON object per executed step), storyboard.svg (the executed steps from the first
/// perception, replans marked) and summary.json.
std::vector<ReportFile> run_report(const LoopConfig& config, const LoopResult& result);

/// One line of log.jsonl.
std::string log_line(const LogEntry& entry, int granularity_deg);

/// Orientations in steps of δ as comma-separated degrees: "0,90,180".
std::string degrees_text(const std::vector<int>& steps, int granularity_deg);

}  // namespace artiplan::pipeline
