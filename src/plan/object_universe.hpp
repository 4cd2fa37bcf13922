#pragma once
// The objects of a task (domain constants and problem objects) with their types, and the type hierarchy,
// for checking plan arguments and enumerating quantified variables.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "artiplan/pddl/ast.hpp"

namespace artiplan::plan::detail {

using ObjectId = std::uint32_t;

class ObjectUniverse {
 public:
  ObjectUniverse(const pddl::Domain& domain, const pddl::Problem& problem);

  [[nodiscard]] std::size_t size() const { return names_.size(); }
  [[nodiscard]] std::optional<ObjectId> find(std::string_view name) const;
  [[nodiscard]] const std::string& name(ObjectId id) const { return names_[id]; }

  /// Whether `object` belongs to one of `types` (an empty list means `object`: every object does).
  [[nodiscard]] bool has_type(ObjectId object, const std::vector<std::string>& types) const;
  /// The objects that belong to one of `types`, in declaration order (constants first).
  [[nodiscard]] std::vector<ObjectId> objects_of(const std::vector<std::string>& types) const;
  /// The declared type(s) of an object as written: "block", "(either a b)", "object".
  [[nodiscard]] std::string declared_type(ObjectId object) const;

 private:
  std::uint32_t type_id(const std::string& name);
  void add_object(const pddl::TypedName& object);
  [[nodiscard]] bool is_subtype(std::uint32_t type, std::uint32_t ancestor) const;

  std::vector<std::string> type_names_;
  std::unordered_map<std::string, std::uint32_t> type_ids_;
  std::vector<std::vector<std::uint32_t>> ancestors_;  // per type: itself, its ancestors, and `object`
  std::vector<std::string> names_;
  std::unordered_map<std::string, ObjectId> ids_;
  std::vector<std::vector<std::uint32_t>> object_types_;  // declared types of each object
};

}  // namespace artiplan::plan::detail
