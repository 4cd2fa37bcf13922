// perception_accuracy: how well rendered scenes of the paper's 7-link object beside a reference tag are read back
// (camera pose given, and taken from the tags on the table; without and with lens distortion), whether defective
// scenes are refused, and how often the relative (basic) and absolute (conditional) readings are wrong under
// orientation noise.
//
//   perception_accuracy [--scenes N] [--granularity DEG] [--max-tilt DEG] [--max-k1 K] [--seed S] [--trials T]
//                       [--reference-size M] [--no-refinement] [--out DIR]
// Prints markdown tables; with --out also writes accuracy.md, noise_study.md, noise_study.svg and example scenes
// there.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>
#include <sstream>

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
  int scenes = 48;
  int granularity = 30;
  double max_tilt = 30;
  double min_distance = 0.9, max_distance = 1.2;
  double max_k1 = 0.3;
  double slop_deg = 1.0;  // how far a real link sits from its grid angle
  double reference_size = 0.05;
  bool refine_corners = true;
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

constexpr int kReferenceId = 0;

struct SampledScene {
  articulated::ObjectDescription object;  // with the reference tag
  CameraDescription camera;               // pinhole, true pose
  std::array<double, 5> distortion{};     // applied in the distorted condition
  std::vector<double> absolute;           // rendered orientations (grid + slop)
  std::vector<int> steps;                 // the grid configuration
  RenderOptions render;
  double tilt = 0, distance = 0;
  int granularity = 30;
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

double point_segment(cv::Vec2d p, cv::Vec2d a, cv::Vec2d b) {
  const cv::Vec2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.dot(ab), 0.0, 1.0);
  return cv::norm(p - (a + t * ab));
}

double segment_distance(cv::Vec2d p1, cv::Vec2d p2, cv::Vec2d q1, cv::Vec2d q2) {
  return std::min(
      {point_segment(p1, q1, q2), point_segment(p2, q1, q2), point_segment(q1, p1, p2), point_segment(q2, p1, p2)});
}

// Tags that do not cover each other, non-adjacent links that do not cross, no bar under a tag that is not its own
// (the reference tag lies on the bare table), and every tag inside the image with a margin; rejection sampling.
bool acceptable(const Scene& scene, const CameraDescription& camera, double paper, double reference_paper) {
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
    auto paper_of = [&](const SceneTag& tag) { return tag.id == kReferenceId ? reference_paper : paper; };
    const auto quad = paper_quad(scene.tags[i], paper_of(scene.tags[i]));
    for (std::size_t j = i + 1; j < scene.tags.size(); ++j) {
      std::vector<cv::Point2f> overlap;
      if (cv::intersectConvexConvex(quad, paper_quad(scene.tags[j], paper_of(scene.tags[j])), overlap) > 0)
        return false;
    }
    if (scene.tags[i].id == kReferenceId)
      for (std::size_t b = 0; b < n; ++b)
        if (point_segment({scene.tags[i].pose.x, scene.tags[i].pose.y}, ends[b], ends[b + 1]) <
            scene.bars[b].width_m / 2 + reference_paper * 0.75)
          return false;
    for (const cv::Point2f& corner : quad) {
      const cv::Vec3d p = camera.pose->to_camera({corner.x, corner.y, 0});
      if (p[2] <= 0) return false;
      const double u = camera.fx * p[0] / p[2] + camera.cx, v = camera.fy * p[1] / p[2] + camera.cy;
      const double margin = 0.07 * camera.width;  // distortion moves points by up to a few percent of the width
      if (u < margin || v < margin || u > camera.width - margin || v > camera.height - margin) return false;
    }
  }
  return true;
}

SampledScene sample_scene(const articulated::ObjectDescription& prototype, const CameraDescription& camera_prototype,
                          const Settings& settings, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto between = [&](double low, double high) { return low + (high - low) * unit(rng); };
  const int granularity = settings.granularity, turn = 360 / granularity;
  const TagFamilyInfo info = tag_family_info(prototype.tag_family);
  const double paper = prototype.tag_size_m * (info.total_width + 2) / info.width_at_border;
  for (int attempt = 0; attempt < 200000; ++attempt) {
    SampledScene s;
    s.object = prototype;
    s.object.reference_tag_id = kReferenceId;
    s.granularity = granularity;
    s.camera = camera_prototype;
    s.camera.distortion = {0, 0, 0, 0, 0};
    // A random walk on the grid: each joint turns by a random multiple of δ (never folding back).
    int heading = static_cast<int>(rng() % static_cast<std::uint64_t>(turn));
    for (std::size_t i = 0; i < prototype.object.num_links(); ++i) {
      if (i > 0) heading = (heading + static_cast<int>(rng() % static_cast<std::uint64_t>(turn))) % turn;
      s.steps.push_back(heading);
      s.absolute.push_back(heading * granularity + settings.slop_deg * (2 * unit(rng) - 1));
    }
    // The chain beside the reference tag (the table origin); the camera looks at the middle of both.
    s.object.object.base = {0, 0, 0};
    const auto points = articulated::chain_points(s.object.object, s.absolute);
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (const auto& p : points) {
      min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
    const double side = 2 * kPi * unit(rng), away = between(0.12, 0.3);
    const cv::Vec2d centre(away * std::cos(side), away * std::sin(side));
    s.object.object.base = {centre[0] - (min_x + max_x) / 2, centre[1] - (min_y + max_y) / 2, 0};
    const cv::Vec3d target(centre[0] / 2, centre[1] / 2, 0);
    s.tilt = settings.max_tilt * unit(rng);
    s.distance = between(settings.min_distance, settings.max_distance);
    const double azimuth = 2 * kPi * unit(rng);
    const cv::Vec3d outward(std::cos(azimuth), std::sin(azimuth), 0);
    const double t = s.tilt * kPi / 180;
    s.camera.pose =
        look_at(target + s.distance * (std::sin(t) * outward + cv::Vec3d(0, 0, std::cos(t))), target, -outward);
    s.camera.reference_tag_size_m = settings.reference_size;
    if (!acceptable(make_scene(s.object, s.absolute, settings.reference_size), s.camera, paper,
                    paper * settings.reference_size / prototype.tag_size_m))
      continue;
    const double k1 = settings.max_k1 * (2 * unit(rng) - 1);
    s.distortion = {k1, -0.3 * k1 * std::abs(k1) * unit(rng), 0.001 * (2 * unit(rng) - 1), 0.001 * (2 * unit(rng) - 1),
                    0};
    s.render.noise_sigma = between(1, 6);
    s.render.blur_sigma_px = between(0.3, 1.0);
    s.render.brightness = between(0.6, 1.3);
    s.render.contrast = between(0.5, 1.0);
    s.render.seed = rng();
    return s;
  }
  throw std::runtime_error("no acceptable scene found");
}

// ---- the accuracy run -------------------------------------------------------------------------------------------

struct Condition {
  bool distortion = false;
  bool from_reference = false;
};

struct AccuracyRow {
  Condition condition;
  int scenes = 0, correct = 0, refused = 0, wrong = 0;
  int defective = 0, defective_refused = 0;
  std::vector<std::string> defect_outcomes;  // per defect: the error kinds it was refused with
  std::vector<double> errors;
};

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double position = q * (values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(position);
  const std::size_t above = std::min(values.size() - 1, below + 1);
  return values[below] + (position - below) * (values[above] - values[below]);
}

CameraDescription camera_for(const SampledScene& s, const Condition& c) {
  CameraDescription camera = s.camera;
  if (c.distortion) camera.distortion = s.distortion;
  camera.pose_from_reference_tag = c.from_reference;
  return camera;
}

PerceptionOptions reading_options(const Settings& settings) {
  PerceptionOptions options;
  options.granularity_deg = settings.granularity;
  options.unknown_tag_is_error = true;
  options.refine_corners = settings.refine_corners;
  return options;
}

// A readable scene: read, compared with the truth.
void read_scene(const SampledScene& s, const cv::Mat& image, AccuracyRow& row, const Settings& settings, int index) {
  ++row.scenes;
  try {
    const Perception p = perceive(image, s.object, camera_for(s, row.condition), reading_options(settings));
    for (std::size_t i = 0; i < s.absolute.size(); ++i)
      row.errors.push_back(std::abs(std::remainder(p.links[i].absolute_deg - s.absolute[i], 360.0)));
    (p.configuration_steps == s.steps ? row.correct : row.wrong) += 1;
  } catch (const PerceptionError& e) {
    ++row.refused;
    std::cerr << "scene " << index << " (tilt " << format("%.1f", s.tilt) << ", k1 "
              << format("%.2f", row.condition.distortion ? s.distortion[0] : 0.0) << "): " << e.what() << "\n";
  }
}

// The defects of the issue's scenes, each applied to a sampled scene: they must all be refused.
const char* const kDefects[] = {"missing tag",   "duplicate tag", "unknown id",
                                "halfway angle", "broken chain",  "heavy blur and noise"};

std::optional<std::pair<Scene, RenderOptions>> defective(const SampledScene& s, int defect, double paper,
                                                         std::mt19937_64& rng) {
  RenderOptions render = s.render;
  const double reference_paper = paper * s.camera.reference_tag_size_m / s.object.tag_size_m;
  Scene scene = make_scene(s.object, s.absolute, s.camera.reference_tag_size_m);
  auto link_tag = [&](std::size_t link) -> SceneTag& {
    return *std::find_if(scene.tags.begin(), scene.tags.end(),
                         [&](const SceneTag& t) { return t.id == s.object.tags[link].tag_id; });
  };
  auto place_stray = [&](SceneTag stray) -> bool {  // somewhere free in view
    std::uniform_real_distribution<double> offset(-0.35, 0.35);
    for (int attempt = 0; attempt < 2000; ++attempt) {
      Scene trial = scene;
      stray.pose = {offset(rng), offset(rng), 360 * (offset(rng) + 0.35) / 0.7};
      trial.tags.push_back(stray);
      if (acceptable(trial, s.camera, paper, reference_paper)) {
        scene = trial;
        return true;
      }
    }
    return false;
  };
  switch (defect) {
    case 0:
      scene.tags.erase(scene.tags.begin() + 3);
      break;
    case 1:
      if (!place_stray(link_tag(2))) return std::nullopt;
      break;
    case 2: {
      SceneTag stray = link_tag(0);
      stray.id = 40;
      if (!place_stray(stray)) return std::nullopt;
      break;
    }
    case 3: {  // one link exactly between two grid values: the first link (from l4 on) where that scene is drawable
      const std::size_t n = s.absolute.size();
      bool drawn = false;
      for (std::size_t k = 0; k < n && !drawn; ++k) {
        const std::size_t link = (3 + k) % n;
        std::vector<double> halfway = s.absolute;
        halfway[link] = (s.steps[link] + 0.5) * s.granularity;
        scene = make_scene(s.object, halfway, s.camera.reference_tag_size_m);
        drawn = acceptable(scene, s.camera, paper, reference_paper);
      }
      if (!drawn) return std::nullopt;
      break;
    }
    case 4:
      for (std::size_t link = 5; link < s.object.object.num_links(); ++link) {
        scene.bars[link].start.x += 0.06;
        link_tag(link).pose.x += 0.06;
      }
      if (!acceptable(scene, s.camera, paper, reference_paper)) return std::nullopt;
      break;
    default:
      render.blur_sigma_px = 3.5;
      render.noise_sigma = 30;
      break;
  }
  return std::pair{scene, render};
}

// The distinct error kinds of a refusal, in the order found.
std::string refusal_kinds(const PerceptionError& e) {
  std::vector<std::string> kinds;
  for (const Issue& issue : e.issues())
    if (issue.severity == Severity::error &&
        std::find(kinds.begin(), kinds.end(), to_string(issue.kind)) == kinds.end())
      kinds.emplace_back(to_string(issue.kind));
  std::string text;
  for (const std::string& kind : kinds) text += (text.empty() ? "" : ", ") + kind;
  return text;
}

std::vector<AccuracyRow> run_accuracy(const Settings& settings, const articulated::ObjectDescription& object,
                                      const CameraDescription& camera, std::mt19937_64& rng) {
  std::vector<AccuracyRow> rows;
  for (bool distortion : {false, true})
    for (bool from_reference : {false, true}) {
      AccuracyRow row;
      row.condition = {distortion, from_reference};
      rows.push_back(row);
    }
  const TagFamilyInfo info = tag_family_info(object.tag_family);
  const double paper = object.tag_size_m * (info.total_width + 2) / info.width_at_border;
  for (int k = 0; k < settings.scenes; ++k) {
    const SampledScene s = sample_scene(object, camera, settings, rng);
    const Scene scene = make_scene(s.object, s.absolute, settings.reference_size);
    for (bool distortion : {false, true}) {
      CameraDescription drawn = s.camera;
      if (distortion) drawn.distortion = s.distortion;
      const cv::Mat image = render_scene(scene, drawn, s.render);
      if (k == 0 && !settings.out.empty())
        write_png(settings.out + (distortion ? "/example_distorted.png" : "/example.png"), image);
      for (AccuracyRow& row : rows)
        if (row.condition.distortion == distortion) read_scene(s, image, row, settings, k);
    }
    // The first scenes also serve, each with one defect, as scenes that must be refused.
    if (k < static_cast<int>(std::size(kDefects))) {
      const auto bad = defective(s, k, paper, rng);
      if (!bad) continue;
      for (bool distortion : {false, true}) {
        CameraDescription drawn = s.camera;
        if (distortion) drawn.distortion = s.distortion;
        const cv::Mat image = render_scene(bad->first, drawn, bad->second);
        for (AccuracyRow& row : rows) {
          if (row.condition.distortion != distortion) continue;
          ++row.defective;
          row.defect_outcomes.resize(std::size(kDefects), "not drawn");
          try {
            (void)perceive(image, s.object, camera_for(s, row.condition), reading_options(settings));
            std::cerr << "defective scene (" << kDefects[k] << ") was NOT refused\n";
            row.defect_outcomes[static_cast<std::size_t>(k)] = "**read, not refused**";
          } catch (const PerceptionError& e) {
            ++row.defective_refused;
            row.defect_outcomes[static_cast<std::size_t>(k)] = refusal_kinds(e);
          }
        }
      }
    }
  }
  return rows;
}

std::string accuracy_table(const std::vector<AccuracyRow>& rows, const Settings& settings) {
  std::ostringstream out;
  out << "Rendered 640x480 scenes of the 7-link object (20 cm links, 5 cm tag36h11 tags) beside a "
      << settings.reference_size * 100 << " cm reference tag, granularity " << settings.granularity
      << " deg, links within +-" << settings.slop_deg << " deg of their grid angle; camera " << settings.min_distance
      << "-" << settings.max_distance << " m from the scene, tilt uniform in [0, " << settings.max_tilt
      << "] deg, brightness 0.6-1.3, contrast 0.5-1.0, blur sigma 0.3-1.0 px, noise sigma 1-6 grey levels; distortion "
         "k1 uniform in "
         "[-"
      << settings.max_k1 << ", " << settings.max_k1
      << "] (k2 = -0.3 k1|k1|·U(0,1), |p1|, |p2| <= 0.001). Every scene is drawn without and with its distortion and "
         "read with the camera pose given and with the pose taken from the tags on the table.\n\n";
  out << "| distortion | camera pose | scenes | read correctly | refused | wrong | median error (deg) | 95% (deg) | "
         "max error (deg) | defective scenes refused |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const AccuracyRow& r : rows)
    out << "| " << (r.condition.distortion ? "k1 in +-" + format("%.2f", settings.max_k1) : std::string("none"))
        << " | " << (r.condition.from_reference ? "from the tags" : "given") << " | " << r.scenes << " | " << r.correct
        << "/" << r.scenes << " | " << r.refused << " | " << r.wrong << " | "
        << format("%.3f", percentile(r.errors, 0.5)) << " | " << format("%.3f", percentile(r.errors, 0.95)) << " | "
        << format("%.3f", percentile(r.errors, 1.0)) << " | " << r.defective_refused << "/" << r.defective << " |\n";
  out << "\nDefective scenes (one defect each, drawn on the first scenes), and what each reading was refused "
         "with:\n\n| defect |";
  for (const AccuracyRow& r : rows)
    out << " " << (r.condition.distortion ? "distorted" : "no distortion") << ", pose "
        << (r.condition.from_reference ? "from the tags" : "given") << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < rows.size(); ++i) out << "---|";
  out << "\n";
  for (std::size_t d = 0; d < std::size(kDefects); ++d) {
    out << "| " << kDefects[d] << " |";
    for (const AccuracyRow& r : rows)
      out << " " << (d < r.defect_outcomes.size() ? r.defect_outcomes[d] : "not drawn") << " |";
    out << "\n";
  }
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
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << left - 8 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">" << i * 20
        << "%</text>\n";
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
        const double value = reading == 0   ? p.rates.conditional
                             : reading == 1 ? p.rates.basic_from_tags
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
  app.add_option("--scenes", settings.scenes, "readable scenes")->check(CLI::Range(1, 10000));
  app.add_option("--granularity", settings.granularity, "rotation step of the configurations, degrees")
      ->check(CLI::IsMember({90, 60, 45, 30, 20, 15}));
  app.add_option("--max-tilt", settings.max_tilt, "largest camera tilt, degrees")->check(CLI::Range(0.0, 60.0));
  app.add_option("--max-k1", settings.max_k1, "largest |k1| of the distorted scenes")->check(CLI::Range(0.0, 0.5));
  app.add_option("--reference-size", settings.reference_size, "edge of the reference tag's black square, metres")
      ->check(CLI::Range(0.02, 0.2));
  bool detector_corners = false;
  app.add_flag("--no-refinement", detector_corners, "keep the detector's corners (no pattern fit)");
  app.add_option("--slop", settings.slop_deg, "links lie within +-this of their grid angle, degrees");
  app.add_option("--seed", settings.seed, "seed of scenes and noise");
  app.add_option("--trials", settings.trials, "trials per cell of the noise study (0: skip it)");
  app.add_option("--object", settings.object_path, "object description");
  app.add_option("--camera", settings.camera_path, "camera description (its intrinsics are used)");
  app.add_option("--out", settings.out, "directory for the tables, the SVG plot and example scenes");
  CLI11_PARSE(app, argc, argv);
  settings.refine_corners = !detector_corners;
  try {
    if (!settings.out.empty()) std::filesystem::create_directories(settings.out);
    const auto object = articulated::load_object_description(settings.object_path);
    const auto camera = load_camera_description(settings.camera_path);
    std::mt19937_64 rng(settings.seed);
    const std::vector<AccuracyRow> rows = run_accuracy(settings, object, camera, rng);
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
    for (const AccuracyRow& r : rows)  // the issue's targets
      good = good && r.correct == r.scenes && percentile(r.errors, 0.5) <= 0.1 && percentile(r.errors, 1.0) <= 1.0 &&
             r.defective_refused == r.defective;
    std::cout << (good ? "\nall targets met\n" : "\nSOME TARGETS MISSED\n");
    return good ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "perception_accuracy: " << e.what() << "\n";
    return 2;
  }
}
