#pragma once
// What can go wrong when an image is read as a configuration. Each finding names the tag or the link; findings of
// error severity end the reading with a PerceptionError (the CLI maps it to exit code 7).

#include <stdexcept>
#include <string>
#include <vector>

namespace artiplan::perception {

enum class IssueKind {
  image_unreadable,       ///< the image could not be decoded or has the wrong size
  tag_missing,            ///< a link's tag was not detected
  duplicate_tag,          ///< a tag id was detected more than once
  unknown_tag,            ///< a detected id belongs to no link (nor the reference tag)
  out_of_plane,           ///< a tag is tilted out of, or raised above, the table plane
  poor_detection,         ///< a tag's reprojection error or decision margin is poor
  broken_chain,           ///< a joint gap between consecutive links (or to the object's base) is too large
  ambiguous_angle,        ///< an angle is too far from every allowed discrete value
  reference_tag_missing,  ///< the camera pose is to come from a reference tag that was not seen
  /// The tags on the table fit two table planes equally well (a lone small tag's two-fold pose ambiguity): the
  /// camera pose is not guessed.
  table_frame_ambiguous,
  /// The evidence for the table frame disagrees: a reference tag not coplanar with the others or moved from its
  /// place, most tags off the plane the rest define, or several images giving different camera poses.
  table_frame_inconsistent,
  /// A link's tag is hidden while the link is held (PerceptionOptions::held_links): an expected condition during
  /// execution; look again once the gripper has moved.
  tag_occluded,
  /// A link's readings over several frames disagree (it moved, or its tag is poorly seen): not fused.
  unstable_link,
};
const char* to_string(IssueKind kind);

enum class Severity { warning, error };

struct Issue {
  IssueKind kind = IssueKind::tag_missing;
  Severity severity = Severity::error;
  int tag_id = -1;       ///< the tag concerned, or -1
  std::size_t link = 0;  ///< the link concerned (1-based), or 0
  std::string message;   ///< names the tag or link and the measured value against its limit
};

/// Thrown when a reading has at least one error; `kind()` is that of the first error, `issues()` holds every
/// finding (errors and warnings) so that a caller can show them all at once.
class PerceptionError : public std::runtime_error {
 public:
  explicit PerceptionError(std::vector<Issue> issues);
  PerceptionError(IssueKind kind, const std::string& message);
  [[nodiscard]] IssueKind kind() const { return kind_; }
  [[nodiscard]] const std::vector<Issue>& issues() const { return issues_; }
  /// Every error is a tag_occluded: the reading failed only because held links' tags are hidden.
  [[nodiscard]] bool only_occlusion() const;
  /// The links (1-based, ascending) whose tags are hidden (tag_occluded findings).
  [[nodiscard]] std::vector<std::size_t> occluded_links() const;

 private:
  IssueKind kind_;
  std::vector<Issue> issues_;
};

}  // namespace artiplan::perception
