#include "report.hpp"

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "svg_plot.hpp"

namespace artiplan::experiments {

namespace {

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

// One size of one series under one engine: means over the solved instances.
struct Cell {
  int runs = 0, solved = 0;
  double time = 0, expanded = 0, length = 0, optimum = 0;
  void add(const RunRecord& r) {
    if (r.status == "skipped") return;
    ++runs;
    if (!r.solved()) return;
    ++solved;
    time += r.total_seconds;
    expanded += static_cast<double>(r.expanded);
    length += static_cast<double>(r.plan_length);
    optimum += static_cast<double>(r.optimal_length);
  }
  [[nodiscard]] double mean(double sum) const { return solved ? sum / solved : 0; }
};

// (series, model, granularity, joints) -> engine -> cell
using Key = std::tuple<std::string, std::string, int, std::size_t>;
std::map<Key, std::map<std::string, Cell>> aggregate(const std::vector<RunRecord>& records) {
  std::map<Key, std::map<std::string, Cell>> cells;
  for (const RunRecord& r : records)
    cells[{r.instance.series, articulated::to_string(r.instance.model), r.instance.granularity_deg, r.instance.joints}]
         [r.engine]
             .add(r);
  return cells;
}

std::string table(const std::map<Key, std::map<std::string, Cell>>& cells, const std::string& series,
                  const std::vector<std::string>& engines, const char* what) {
  std::ostringstream md;
  md << "| model | δ | joints | optimal |";
  for (const auto& e : engines) md << ' ' << e << " |";
  md << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < engines.size(); ++i) md << "---|";
  md << '\n';
  for (const auto& [key, by_engine] : cells) {
    if (std::get<0>(key) != series) continue;
    double optimum = 0;
    int n = 0;
    for (const auto& [engine, cell] : by_engine)
      if (cell.solved) {
        optimum = cell.mean(cell.optimum);
        n = 1;
      }
    md << "| " << std::get<1>(key) << " | " << std::get<2>(key) << " | " << std::get<3>(key) << " | "
       << (n ? fixed(optimum, 1) : "?") << " |";
    for (const auto& e : engines) {
      const auto it = by_engine.find(e);
      if (it == by_engine.end() || it->second.runs == 0) {
        md << " – |";
        continue;
      }
      const Cell& c = it->second;
      if (c.solved == 0) {
        md << " 0/" << c.runs << " |";
        continue;
      }
      const std::string solved =
          c.solved < c.runs ? " (" + std::to_string(c.solved) + "/" + std::to_string(c.runs) + ")" : "";
      if (std::string(what) == "time")
        md << ' ' << fixed(c.mean(c.time), 3) << solved << " |";
      else if (std::string(what) == "expanded")
        md << ' ' << fixed(c.mean(c.expanded), 0) << solved << " |";
      else
        md << ' ' << fixed(c.mean(c.length), 1) << solved << " |";
    }
    md << '\n';
  }
  return md.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text)) throw std::runtime_error("cannot write " + path);
}

}  // namespace

std::string csv_header() {
  return "series,model,joints,granularity_deg,instance,seed,engine,status,valid,ground_s,search_s,total_s,expanded,"
         "generated,plan_length,optimal_length,operators,conditional_effects,message\n";
}

std::string csv_row(const RunRecord& r) {
  std::ostringstream row;
  row << r.instance.series << ',' << articulated::to_string(r.instance.model) << ',' << r.instance.joints << ','
      << r.instance.granularity_deg << ',' << r.instance.instance << ',' << r.instance.seed << ',' << r.engine << ','
      << r.status << ',' << (r.valid ? 1 : 0) << ',' << fixed(r.ground_seconds, 4) << ',' << fixed(r.search_seconds, 4)
      << ',' << fixed(r.total_seconds, 4) << ',' << r.expanded << ',' << r.generated << ',' << r.plan_length << ','
      << r.optimal_length << ',' << r.operators << ',' << r.conditional_effects << ',' << quoted(r.message) << '\n';
  return row.str();
}

std::vector<RunRecord> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<RunRecord> records;
  std::string line;
  std::getline(in, line);  // header
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    // The message is the last field and the only quoted one.
    const auto quote = line.find(",\"");
    if (quote == std::string::npos) throw std::runtime_error(path + ":" + std::to_string(number) + ": no message field");
    std::vector<std::string> f;
    std::stringstream fields(line.substr(0, quote));
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    if (f.size() != 18) throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 19 fields");
    RunRecord r;
    try {
      r.instance.series = f[0];
      r.instance.model = f[1] == "basic" ? articulated::Model::basic : articulated::Model::conditional;
      r.instance.joints = std::stoul(f[2]);
      r.instance.granularity_deg = std::stoi(f[3]);
      r.instance.instance = std::stoi(f[4]);
      r.instance.seed = std::stoull(f[5]);
      r.engine = f[6];
      r.status = f[7];
      r.valid = f[8] == "1";
      r.ground_seconds = std::stod(f[9]);
      r.search_seconds = std::stod(f[10]);
      r.total_seconds = std::stod(f[11]);
      r.expanded = std::stoull(f[12]);
      r.generated = std::stoull(f[13]);
      r.plan_length = std::stoul(f[14]);
      r.optimal_length = std::stoul(f[15]);
      r.operators = std::stoul(f[16]);
      r.conditional_effects = std::stoul(f[17]);
    } catch (const std::logic_error&) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": malformed number");
    }
    r.message = line.substr(quote + 2, line.size() >= quote + 3 ? line.size() - quote - 3 : 0);
    records.push_back(std::move(r));
  }
  return records;
}

std::string markdown_report(const std::vector<RunRecord>& records, const std::vector<std::string>& engines,
                            const std::string& settings) {
  const auto cells = aggregate(records);
  std::set<std::string> series;
  for (const RunRecord& r : records) series.insert(r.instance.series);
  std::size_t invalid = 0, solved = 0;
  for (const RunRecord& r : records) {
    solved += r.status == "solved";
    invalid += r.status == "solved" && !r.valid;
  }
  std::ostringstream md;
  md << "<!-- written by artiplan-experiments -->\n" << settings << "\n\n";
  md << "Plans found: " << solved << "; invalid among them: " << invalid
     << ". Cells: mean over the solved instances; `(s/n)` when only s of n were solved, `0/n` when none, "
        "`–` when skipped (the engine ran out of time or memory on every instance of a smaller size).\n";
  for (const std::string& s : series) {
    md << "\n### Series " << s << "\n\n#### Total time (s: grounding + search)\n\n" << table(cells, s, engines, "time");
    md << "\n#### Expanded states\n\n" << table(cells, s, engines, "expanded");
    md << "\n#### Plan length (compare with the optimal column)\n\n" << table(cells, s, engines, "length");
  }
  return md.str();
}

std::vector<std::string> write_plots(const std::vector<RunRecord>& records, const std::vector<std::string>& engines,
                                     const std::string& fig7_engine, const std::string& directory) {
  const auto cells = aggregate(records);
  std::vector<std::string> written;
  // Points of one engine along one (series, model, granularity) line.
  auto line = [&](const std::string& series, const std::string& model, int delta, const std::string& engine,
                  bool ratio) {
    PlotLine l;
    for (const auto& [key, by_engine] : cells) {
      if (std::get<0>(key) != series || std::get<1>(key) != model || std::get<2>(key) != delta) continue;
      const auto it = by_engine.find(engine);
      if (it == by_engine.end() || it->second.solved == 0) continue;
      const Cell& c = it->second;
      const double y = ratio ? (c.optimum > 0 ? c.length / c.optimum : 1.0) : c.mean(c.time);
      l.points.emplace_back(static_cast<double>(std::get<3>(key)), y);
    }
    return l;
  };
  auto emit = [&](const std::string& name, const PlotSpec& spec, const std::vector<PlotLine>& lines) {
    write_text(directory + "/" + name, line_plot_svg(spec, lines));
    written.push_back(name);
  };

  std::vector<PlotLine> fig6, lengths, basic;
  for (const auto& e : engines) {
    PlotLine l = line("fig6", "conditional", 90, e, false);
    l.name = e;
    fig6.push_back(l);
    PlotLine r = line("fig6", "conditional", 90, e, true);
    r.name = e;
    lengths.push_back(r);
    PlotLine b = line("basic", "basic", 90, e, false);
    PlotLine large = line("large", "basic", 90, e, false);
    b.points.insert(b.points.end(), large.points.begin(), large.points.end());
    b.name = e;
    basic.push_back(b);
  }
  emit("fig6_conditional_runtime.svg",
       {"Conditional model, 90 deg (cf. Fig. 6): mean time", "joints", "seconds (log)", false, true}, fig6);
  emit("fig6_plan_length_ratio.svg",
       {"Conditional model, 90 deg: plan length / optimal", "joints", "plan length / optimum", false, false}, lengths);
  emit("basic_runtime.svg", {"Basic model, 90 deg: mean time", "joints (log)", "seconds (log)", true, true}, basic);
  std::vector<PlotLine> fig7;
  for (int delta : {90, 60, 30}) {
    PlotLine l = line("fig7", "conditional", delta, fig7_engine, false);
    l.name = std::to_string(delta) + " deg";
    fig7.push_back(l);
  }
  emit("fig7_granularity_" + fig7_engine + ".svg",
       {"Conditional model, " + fig7_engine + " (cf. Fig. 7): mean time by granularity", "joints", "seconds (log)",
        false, true},
       fig7);
  return written;
}

}  // namespace artiplan::experiments
