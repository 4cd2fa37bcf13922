// perception_accuracy: how well rendered scenes of the paper's 7-link object are read back, and how often the
// relative (basic) and absolute (conditional) readings are wrong under orientation noise.
//
//   perception_accuracy [--scenes N] [--noise SIGMA] [--blur PX] [--max-tilt DEG] [--seed S] [--trials T]
//                       [--out DIR]
// Prints markdown tables; with --out also writes accuracy.md, noise_study.md, noise_study.svg and an example
// scene per granularity there.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "artiplan/articulated/object_file.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/noise_study.hpp"
#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/render.hpp"
#include "artiplan/perception/tag_detector.hpp"

namespace {

using namespace artiplan;
using namespace artiplan::perception;
constexpr double kPi = 3.14159265358979323846;

struct Settings {
  int scenes = 30;
  double noise = 4.0;
  double blur = 0.6;
  double max_tilt = 30;
  double slop_deg = 1.0;  // how far a real link sits from its grid angle
  std::uint64_t seed = 2017;
  int trials = 20000;
  std::string out;
  std::string object_path = std::string(ARTIPLAN_SOURCE_DIR) + "/data/demo/seven_links.json";
  std::string camera_path = std::string(ARTIPLAN_SOURCE_DIR) + "/data/demo/camera_tilted.json";
};

std::string format(const char* pattern, double a, double b = 0, double c = 0, double d = 0) {
  char text[128];
  std::snprintf(text, sizeof text, pattern, a, b, c, d);
  return text;
}

// ---- scene sampling ---------------------------------------------------------------------------------------------

struct SampledScene {
  articulated::ObjectDescription object;
  CameraDescription camera;
  std::vector<double> absolute;  // rendered orientations (grid + slop)
  std::vector<int> steps;        // the grid configuration
  double tilt = 0;
};

// The four corners of a tag's paper on the table.
std::vector<cv::Point2f> paper_quad(const SceneTag& tag, double paper) {
  const double c = std::cos(tag.pose.theta_deg * kPi / 180), s = std::sin(tag.pose.theta_deg * kPi / 180);
  const double h = paper / 2;
  std::vector<cv::Point2f> quad;
  for (const auto& [a, b] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}})
    quad.emplace_back(static_cast<float>(tag.pose.x + c * a - s * b), static_cast<float>(tag.pose.y + s * a + c * b));
  return quad;
}

double segment_distance(cv::Vec2d p1, cv::Vec2d p2, cv::Vec2d q1, cv::Vec2d q2) {
  auto point_segment = [](cv::Vec2d p, cv::Vec2d a, cv::Vec2d b) {
    const cv::Vec2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.dot(ab), 0.0, 1.0);
    return cv::norm(p - (a + t * ab));
  };
  return std::min({point_segment(p1, q1, q2), point_segment(p2, q1, q2), point_segment(q1, p1, p2),
                   point_segment(q2, p1, p2)});
}

// A configuration whose tags do not cover each other, whose non-adjacent links do not cross, and which the camera
// sees whole; rejection sampling.
bool acceptable(const Scene& scene, const CameraDescription& camera, double paper) {
  const std::size_t n = scene.bars.size();
  std::vector<cv::Vec2d> ends;
  for (const SceneBar& bar : scene.bars) ends.emplace_back(bar.start.x, bar.start.y);
  const SceneBar& last = scene.bars.back();
  ends.emplace_back(last.start.x + last.length_m * std::cos(last.heading_deg * kPi / 180),
                    last.start.y + last.length_m * std::sin(last.heading_deg * kPi / 180));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j)
      if (segment_distance(ends[i], ends[i + 1], ends[j], ends[j + 1]) < scene.bars[i].width_m) return false;
  for (std::size_t i = 0; i + 1 < n; ++i)  // folded back onto itself
    if (std::abs(std::remainder(scene.bars[i + 1].heading_deg - scene.bars[i].heading_deg, 360.0)) > 150) return false;
  for (std::size_t i = 0; i < scene.tags.size(); ++i) {
    const auto quad = paper_quad(scene.tags[i], paper);
    for (std::size_t j = i + 1; j < scene.tags.size(); ++j) {
      std::vector<cv::Point2f> overlap;
      if (cv::intersectConvexConvex(quad, paper_quad(scene.tags[j], paper), overlap) > 0) return false;
    }
    for (const cv::Point2f& corner : quad) {
      const cv::Vec3d p = camera.pose->to_camera({corner.x, corner.y, 0});
      if (p[2] <= 0) return false;
      const double u = camera.fx * p[0] / p[2] + camera.cx, v = camera.fy * p[1] / p[2] + camera.cy;
      if (u < 8 || v < 8 || u > camera.width - 9 || v > camera.height - 9) return false;
    }
  }
  return true;
}

SampledScene sample_scene(const articulated::ObjectDescription& prototype, const CameraDescription& camera_prototype,
                          int granularity, const Settings& settings, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int turn = 360 / granularity;
  const TagFamilyInfo info = tag_family_info(prototype.tag_family);
  const double paper = prototype.tag_size_m * (info.total_width + 2) / info.width_at_border;
  for (int attempt = 0; attempt < 100000; ++attempt) {
    SampledScene s;
    s.object = prototype;
    s.camera = camera_prototype;
    s.tilt = settings.max_tilt * unit(rng);
    const double azimuth = 2 * kPi * unit(rng), distance = 0.95 + 0.1 * unit(rng);
    const cv::Vec3d away(std::cos(azimuth), std::sin(azimuth), 0);
    const double t = s.tilt * kPi / 180;
    s.camera.pose = look_at(distance * (std::sin(t) * away + cv::Vec3d(0, 0, std::cos(t))), {0, 0, 0}, -away);
    // A random walk on the grid: each joint turns by a random multiple of δ (never folding back).
    s.steps.clear();
    s.absolute.clear();
    int heading = static_cast<int>(rng() % static_cast<std::uint64_t>(turn));
    for (std::size_t i = 0; i < prototype.object.num_links(); ++i) {
      if (i > 0) heading = (heading + static_cast<int>(rng() % static_cast<std::uint64_t>(turn))) % turn;
      s.steps.push_back(heading);
      s.absolute.push_back(heading * granularity + settings.slop_deg * (2 * unit(rng) - 1));
    }
    // Centre the object under the camera's target.
    s.object.object.base = {0, 0, 0};
    const auto points = articulated::chain_points(s.object.object, s.absolute);
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (const auto& p : points) {
      min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
    s.object.object.base = {-(min_x + max_x) / 2, -(min_y + max_y) / 2, 0};
    if (acceptable(make_scene(s.object, s.absolute), s.camera, paper)) return s;
  }
  throw std::runtime_error("no acceptable scene found");
}

// ---- the accuracy run -------------------------------------------------------------------------------------------

struct AccuracyRow {
  int granularity = 0;
  int scenes = 0, failures = 0, correct_conditional = 0, correct_basic = 0;
  std::size_t tags_expected = 0, tags_found = 0;
  std::vector<double> errors;
  double max_tilt_seen = 0;
};

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double position = q * (values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(position);
  const std::size_t above = std::min(values.size() - 1, below + 1);
  return values[below] + (position - below) * (values[above] - values[below]);
}

AccuracyRow run_granularity(int granularity, const Settings& settings, const articulated::ObjectDescription& object,
                            const CameraDescription& camera, std::mt19937_64& rng) {
  AccuracyRow row;
  row.granularity = granularity;
  for (int k = 0; k < settings.scenes; ++k) {
    const SampledScene s = sample_scene(object, camera, granularity, settings, rng);
    RenderOptions render;
    render.noise_sigma = settings.noise;
    render.blur_sigma_px = settings.blur;
    render.seed = rng();
    const cv::Mat image = render_scene(make_scene(s.object, s.absolute), s.camera, render);
    if (k == 0 && !settings.out.empty())
      write_png(settings.out + "/example_" + std::to_string(granularity) + ".png", image);
    ++row.scenes;
    row.max_tilt_seen = std::max(row.max_tilt_seen, s.tilt);
    row.tags_expected += s.object.tags.size();
    PerceptionOptions options;
    options.granularity_deg = granularity;
    const std::vector<TagDetection> detections = TagDetector(object.tag_family, options.detector).detect(image);
    for (const auto& tag : s.object.tags)
      row.tags_found += std::count_if(detections.begin(), detections.end(),
                                      [&](const TagDetection& d) { return d.id == tag.tag_id; }) > 0;
    try {
      const Perception conditional = read_configuration(detections, s.object, s.camera, options);
      for (std::size_t i = 0; i < s.absolute.size(); ++i)
        row.errors.push_back(std::abs(std::remainder(conditional.links[i].absolute_deg - s.absolute[i], 360.0)));
      row.correct_conditional += conditional.configuration_steps == s.steps;
      options.model = articulated::Model::basic;
      row.correct_basic += read_configuration(detections, s.object, s.camera, options).configuration_steps == s.steps;
    } catch (const PerceptionError& e) {
      ++row.failures;
      std::cerr << "scene " << k << " at " << granularity << " deg: " << e.what() << "\n";
    }
  }
  return row;
}

std::string accuracy_table(const std::vector<AccuracyRow>& rows, const Settings& settings) {
  std::ostringstream out;
  out << "Rendered 640x480 scenes of the 7-link object (20 cm links, 5 cm tag36h11 tags), camera 0.95-1.05 m from "
         "the table centre, tilt uniform in [0, "
      << settings.max_tilt << "] deg, sensor noise sigma " << settings.noise << " grey levels, blur sigma "
      << settings.blur << " px, links placed within +-" << settings.slop_deg << " deg of their grid angle.\n\n";
  out << "| granularity | scenes | tags found | median error (deg) | 95% (deg) | max error (deg) | "
         "configuration correct (conditional) | configuration correct (basic) | failed readings |\n";
  out << "|---|---|---|---|---|---|---|---|---|\n";
  for (const AccuracyRow& r : rows)
    out << "| " << r.granularity << " | " << r.scenes << " | " << r.tags_found << "/" << r.tags_expected << " | "
        << format("%.3f", percentile(r.errors, 0.5)) << " | " << format("%.3f", percentile(r.errors, 0.95)) << " | "
        << format("%.3f", percentile(r.errors, 1.0)) << " | " << r.correct_conditional << "/" << r.scenes << " | "
        << r.correct_basic << "/" << r.scenes << " | " << r.failures << " |\n";
  return out.str();
}

// ---- the noise study --------------------------------------------------------------------------------------------

struct StudyPoint {
  double sigma;
  std::size_t links;
  ReadingErrorRates rates;
};

const std::vector<std::size_t> kStudyLinks{1, 2, 3, 4, 5, 7, 10, 15, 20};
const std::vector<double> kStudySigmas{2, 4, 6};
constexpr int kStudyGranularity = 30;

std::vector<StudyPoint> run_study(const Settings& settings) {
  std::vector<StudyPoint> points;
  for (double sigma : kStudySigmas)
    for (std::size_t links : kStudyLinks)
      points.push_back({sigma, links,
                        reading_error_rates(links, kStudyGranularity, sigma, settings.trials,
                                            settings.seed + links * 131 + static_cast<std::uint64_t>(sigma * 7))});
  return points;
}

std::string study_table(const std::vector<StudyPoint>& points, const Settings& settings) {
  std::ostringstream out;
  out << "Granularity " << kStudyGranularity << " deg, " << settings.trials
      << " random grid configurations per cell, Gaussian noise sigma per perceived orientation. Percentage of "
         "configurations read wrong.\n\n";
  out << "| sigma (deg) | links | conditional (absolute, per tag) | basic (joint = difference of two tags) | "
         "basic (joints sensed, orientations computed forward) |\n|---|---|---|---|---|\n";
  for (const StudyPoint& p : points)
    out << "| " << p.sigma << " | " << p.links << " | " << format("%.2f %%", 100 * p.rates.conditional) << " | "
        << format("%.2f %%", 100 * p.rates.basic_from_tags) << " | " << format("%.2f %%", 100 * p.rates.basic_forward)
        << " |\n";
  return out.str();
}

// A hand-written SVG: percentage wrong against the number of links, one colour per reading, one dash per sigma.
std::string study_svg(const std::vector<StudyPoint>& points) {
  const double width = 720, height = 440, left = 70, right = 230, top = 30, bottom = 60;
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  const double max_links = 20;
  auto x_of = [&](double links) { return left + plot_w * (links - 1) / (max_links - 1); };
  auto y_of = [&](double fraction) { return top + plot_h * (1 - fraction); };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << left << "\" y=\"18\" font-size=\"14\">Configurations read wrong at granularity "
      << kStudyGranularity << " deg</text>\n";
  for (int i = 0; i <= 5; ++i) {
    const double y = y_of(i / 5.0);
    svg << "<line x1=\"" << left << "\" y1=\"" << y << "\" x2=\"" << left + plot_w << "\" y2=\"" << y
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << left - 8 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
        << i * 20 << "%</text>\n";
  }
  for (std::size_t links : kStudyLinks)
    svg << "<text x=\"" << x_of(static_cast<double>(links)) << "\" y=\"" << top + plot_h + 18
        << "\" text-anchor=\"middle\">" << links << "</text>\n";
  svg << "<text x=\"" << left + plot_w / 2 << "\" y=\"" << height - 18 << "\" text-anchor=\"middle\">links</text>\n";
  svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << plot_w << "\" height=\"" << plot_h
      << "\" fill=\"none\" stroke=\"black\"/>\n";
  const char* colours[3] = {"#1b7837", "#2166ac", "#b2182b"};
  const char* names[3] = {"conditional (absolute)", "basic (from tags)", "basic (forward)"};
  const char* dashes[3] = {"", "6,3", "2,3"};
  for (std::size_t s = 0; s < kStudySigmas.size(); ++s)
    for (int reading = 0; reading < 3; ++reading) {
      svg << "<polyline fill=\"none\" stroke=\"" << colours[reading] << "\" stroke-width=\"2\""
          << (s > 0 ? std::string(" stroke-dasharray=\"") + dashes[s] + "\"" : std::string()) << " points=\"";
      for (const StudyPoint& p : points) {
        if (p.sigma != kStudySigmas[s]) continue;
        const double value = reading == 0 ? p.rates.conditional : reading == 1 ? p.rates.basic_from_tags
                                                                                : p.rates.basic_forward;
        svg << x_of(static_cast<double>(p.links)) << "," << y_of(value) << " ";
      }
      svg << "\"/>\n";
    }
  double legend_y = top + 10;
  for (int reading = 0; reading < 3; ++reading, legend_y += 20)
    svg << "<line x1=\"" << width - right + 15 << "\" y1=\"" << legend_y << "\" x2=\"" << width - right + 45
        << "\" y2=\"" << legend_y << "\" stroke=\"" << colours[reading] << "\" stroke-width=\"2\"/><text x=\""
        << width - right + 52 << "\" y=\"" << legend_y + 4 << "\">" << names[reading] << "</text>\n";
  legend_y += 10;
  for (std::size_t s = 0; s < kStudySigmas.size(); ++s, legend_y += 20)
    svg << "<line x1=\"" << width - right + 15 << "\" y1=\"" << legend_y << "\" x2=\"" << width - right + 45
        << "\" y2=\"" << legend_y << "\" stroke=\"black\" stroke-width=\"2\""
        << (s > 0 ? std::string(" stroke-dasharray=\"") + dashes[s] + "\"" : std::string()) << "/><text x=\""
        << width - right + 52 << "\" y=\"" << legend_y + 4 << "\">sigma " << kStudySigmas[s] << " deg</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  CLI::App app{"Accuracy of the perception adapter on rendered scenes, and the relative-vs-absolute noise study"};
  app.add_option("--scenes", settings.scenes, "scenes per granularity")->check(CLI::Range(1, 10000));
  app.add_option("--noise", settings.noise, "sensor noise sigma, grey levels");
  app.add_option("--blur", settings.blur, "blur sigma, pixels");
  app.add_option("--max-tilt", settings.max_tilt, "largest camera tilt, degrees")->check(CLI::Range(0.0, 60.0));
  app.add_option("--slop", settings.slop_deg, "links lie within +-this of their grid angle, degrees");
  app.add_option("--seed", settings.seed, "seed of scenes and noise");
  app.add_option("--trials", settings.trials, "trials per cell of the noise study (0: skip it)");
  app.add_option("--object", settings.object_path, "object description");
  app.add_option("--camera", settings.camera_path, "camera description (its intrinsics are used)");
  app.add_option("--out", settings.out, "directory for the tables, the SVG plot and example scenes");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!settings.out.empty()) std::filesystem::create_directories(settings.out);
    const auto object = articulated::load_object_description(settings.object_path);
    const auto camera = load_camera_description(settings.camera_path);
    std::mt19937_64 rng(settings.seed);
    std::vector<AccuracyRow> rows;
    for (int granularity : {90, 45, 30}) rows.push_back(run_granularity(granularity, settings, object, camera, rng));
    const std::string accuracy = accuracy_table(rows, settings);
    std::cout << accuracy << "\n";
    if (!settings.out.empty()) write_text(settings.out + "/accuracy.md", accuracy);
    if (settings.trials > 0) {
      const auto points = run_study(settings);
      const std::string table = study_table(points, settings);
      std::cout << table;
      if (!settings.out.empty()) {
        write_text(settings.out + "/noise_study.md", table);
        write_text(settings.out + "/noise_study.svg", study_svg(points));
      }
    }
    bool good = true;
    for (const AccuracyRow& r : rows)
      good = good && r.failures == 0 && r.tags_found == r.tags_expected && percentile(r.errors, 0.5) < 1.0 &&
             percentile(r.errors, 1.0) < 2.0 && r.correct_conditional == r.scenes;
    std::cout << (good ? "\nall targets met\n" : "\nSOME TARGETS MISSED\n");
    return good ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "perception_accuracy: " << e.what() << "\n";
    return 2;
  }
}
