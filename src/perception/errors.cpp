#include "artiplan/perception/errors.hpp"

#include <algorithm>

namespace artiplan::perception {
namespace {

const Issue& first_error(const std::vector<Issue>& issues) {
  const auto error =
      std::find_if(issues.begin(), issues.end(), [](const Issue& issue) { return issue.severity == Severity::error; });
  if (error != issues.end()) return *error;
  static const Issue none{IssueKind::image_unreadable, Severity::error, -1, 0, "no issue was given"};
  return issues.empty() ? none : issues.front();
}

std::string describe(const std::vector<Issue>& issues) {
  std::string text;
  for (const Issue& issue : issues) {
    if (issue.severity != Severity::error) continue;
    if (!text.empty()) text += "; ";
    text += issue.message;
  }
  return text.empty() ? first_error(issues).message : text;
}

}  // namespace

const char* to_string(IssueKind kind) {
  switch (kind) {
    case IssueKind::image_unreadable:
      return "image-unreadable";
    case IssueKind::tag_missing:
      return "tag-missing";
    case IssueKind::duplicate_tag:
      return "duplicate-tag";
    case IssueKind::unknown_tag:
      return "unknown-tag";
    case IssueKind::out_of_plane:
      return "out-of-plane";
    case IssueKind::poor_detection:
      return "poor-detection";
    case IssueKind::broken_chain:
      return "broken-chain";
    case IssueKind::ambiguous_angle:
      return "ambiguous-angle";
    case IssueKind::reference_tag_missing:
      return "reference-tag-missing";
    case IssueKind::table_frame_ambiguous:
      return "table-frame-ambiguous";
    case IssueKind::table_frame_inconsistent:
      return "table-frame-inconsistent";
    case IssueKind::tag_occluded:
      return "tag-occluded";
    case IssueKind::unstable_link:
      return "unstable-link";
  }
  return "unknown";
}

PerceptionError::PerceptionError(std::vector<Issue> issues)
    : std::runtime_error(describe(issues)), kind_(first_error(issues).kind), issues_(std::move(issues)) {}

PerceptionError::PerceptionError(IssueKind kind, const std::string& message)
    : std::runtime_error(message), kind_(kind), issues_{Issue{kind, Severity::error, -1, 0, message}} {}

bool PerceptionError::only_occlusion() const {
  bool any = false;
  for (const Issue& issue : issues_) {
    if (issue.severity != Severity::error) continue;
    if (issue.kind != IssueKind::tag_occluded) return false;
    any = true;
  }
  return any;
}

std::vector<std::size_t> PerceptionError::occluded_links() const {
  std::vector<std::size_t> links;
  for (const Issue& issue : issues_)
    if (issue.kind == IssueKind::tag_occluded) links.push_back(issue.link);
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  return links;
}

}  // namespace artiplan::perception
