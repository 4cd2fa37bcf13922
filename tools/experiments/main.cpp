// artiplan-experiments: runs the paper's experiments (Capitanelli et al. 2017, Sec. 5) with every engine of the
// planner core, validates every plan, and writes results.csv, results.md and SVG plots.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "artiplan/search/search.hpp"
#include "report.hpp"
#include "run.hpp"
#include "series.hpp"

using namespace artiplan::experiments;

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream s(text);
  for (std::string part; std::getline(s, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs the articulated-object experiments of Capitanelli et al. (2017) on artiplan's engines"};
  RunOptions run_options;
  std::string series_list = "fig6,fig7,basic,large";
  std::string engine_list;
  std::string out_directory = "experiments-out";
  std::string domains = ARTIPLAN_SOURCE_DOMAINS;
  std::string fig7_engine = "auto";
  int instances = 3;
  std::string from_csv;
  app.add_option("--time-limit", run_options.time_limit_seconds, "seconds per search")->capture_default_str();
  app.add_option("--memory-limit", run_options.memory_limit_mib, "MiB per search")->capture_default_str();
  app.add_option("--series", series_list, "comma-separated: fig6, fig7, basic, large")->capture_default_str();
  app.add_option("--engines", engine_list, "comma-separated engine names (default: every engine)");
  app.add_option("--instances", instances, "instances per size")->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--fig7-engine", fig7_engine, "engine drawn in the Fig. 7 plot")->capture_default_str();
  app.add_option("--domains", domains, "directory of the bundled domains")->capture_default_str();
  app.add_option("-o,--out", out_directory, "output directory")->capture_default_str();
  app.add_option("--from-csv", from_csv, "redraw results.md and the plots from this CSV instead of running");
  CLI11_PARSE(app, argc, argv);

  std::vector<std::string> engines = split(engine_list);
  if (engines.empty())
    for (const auto& info : artiplan::search::engines()) engines.push_back(info.name);
  try {
    std::filesystem::create_directories(out_directory);
    if (!from_csv.empty()) {
      const std::vector<RunRecord> records = read_csv(from_csv);
      std::vector<std::string> seen;
      for (const RunRecord& r : records)
        if (std::find(seen.begin(), seen.end(), r.engine) == seen.end()) seen.push_back(r.engine);
      if (engine_list.empty()) engines = seen;
      std::ofstream(out_directory + "/results.md", std::ios::trunc)
          << markdown_report(records, engines, "Redrawn from " + from_csv + ".");
      for (const std::string& name : write_plots(records, engines, fig7_engine, out_directory))
        std::cerr << "wrote " << out_directory << "/" << name << "\n";
      return 0;
    }
    const Domains parsed = load_domains(domains);
    std::ofstream csv(out_directory + "/results.csv", std::ios::trunc);
    if (!csv) throw std::runtime_error("cannot write " + out_directory + "/results.csv");
    csv << csv_header();

    std::vector<RunRecord> records;
    for (const std::string& series : split(series_list)) {
      // Per (model, granularity) line: an engine that solved nothing at some size because it ran out of time or
      // memory is not run on larger ones (an incomplete engine's quick failure does not count).
      std::map<std::pair<int, int>, std::set<std::string>> given_up;
      std::map<std::tuple<int, int, std::size_t>, std::map<std::string, int>> solved_at;
      const auto instances_of_series = series_instances(series, instances);
      for (std::size_t i = 0; i < instances_of_series.size(); ++i) {
        const InstanceSpec& instance = instances_of_series[i];
        const std::pair<int, int> line{static_cast<int>(instance.model), instance.granularity_deg};
        const auto& skip_set = given_up[line];
        const std::vector<std::string> skip(skip_set.begin(), skip_set.end());
        std::cerr << series << ": " << to_string(instance.model) << ' ' << instance.joints << " joints, "
                  << instance.granularity_deg << " deg, #" << instance.instance << " ..." << std::flush;
        for (RunRecord& r : run_instance(parsed, instance, engines, skip, run_options)) {
          csv << csv_row(r) << std::flush;
          const bool out_of_resources = r.status == "time limit" || r.status == "memory limit";
          solved_at[{line.first, line.second, instance.joints}][r.engine] += !out_of_resources;
          records.push_back(std::move(r));
        }
        std::cerr << " done\n";
        const bool last_of_size = i + 1 == instances_of_series.size() ||
                                  instances_of_series[i + 1].joints != instance.joints ||
                                  instances_of_series[i + 1].granularity_deg != instance.granularity_deg ||
                                  instances_of_series[i + 1].model != instance.model;
        if (last_of_size)
          for (const std::string& engine : engines)
            if (solved_at[{line.first, line.second, instance.joints}][engine] == 0) given_up[line].insert(engine);
      }
    }

    std::ostringstream settings;
    settings << "Settings: time limit " << run_options.time_limit_seconds << " s and memory limit "
             << run_options.memory_limit_mib << " MiB per search; " << instances << " instance(s) per size; series "
             << series_list << ".";
    std::ofstream(out_directory + "/results.md", std::ios::trunc) << markdown_report(records, engines, settings.str());
    for (const std::string& name : write_plots(records, engines, fig7_engine, out_directory))
      std::cerr << "wrote " << out_directory << "/" << name << "\n";
    std::cerr << "wrote " << out_directory << "/results.csv and results.md\n";
  } catch (const std::exception& e) {
    std::cerr << "artiplan-experiments: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
