#include "plan/object_universe.hpp"

#include <algorithm>

namespace artiplan::plan::detail {

namespace {
const std::string object_type = "object";
}

ObjectUniverse::ObjectUniverse(const pddl::Domain& domain, const pddl::Problem& problem) {
  type_id(object_type);
  // Parents first, so that every type's ancestor list can be computed once all declarations are known.
  std::vector<std::vector<std::uint32_t>> parents;
  for (const pddl::TypeDeclaration& declaration : domain.types) {
    const std::uint32_t child = type_id(declaration.name);
    for (const std::string& parent : declaration.parents) {
      const std::uint32_t p = type_id(parent);
      if (parents.size() < type_names_.size()) parents.resize(type_names_.size());
      parents[child].push_back(p);
    }
  }
  parents.resize(type_names_.size());
  // Ancestors by graph search (a cyclic declaration, which the parser rejects, cannot loop here).
  ancestors_.resize(type_names_.size());
  for (std::uint32_t t = 0; t < type_names_.size(); ++t) {
    std::vector<std::uint32_t>& seen = ancestors_[t];
    seen = {t};
    for (std::size_t i = 0; i < seen.size(); ++i)
      for (std::uint32_t p : parents[seen[i]])
        if (std::find(seen.begin(), seen.end(), p) == seen.end()) seen.push_back(p);
    if (std::find(seen.begin(), seen.end(), 0U) == seen.end()) seen.push_back(0);
  }
  for (const pddl::TypedName& constant : domain.constants) add_object(constant);
  for (const pddl::TypedName& object : problem.objects) add_object(object);
}

std::uint32_t ObjectUniverse::type_id(const std::string& name) {
  const auto [it, inserted] = type_ids_.emplace(name, static_cast<std::uint32_t>(type_names_.size()));
  if (inserted) {
    type_names_.push_back(name);
    if (!ancestors_.empty()) ancestors_.push_back({it->second, 0});  // a type used but never declared
  }
  return it->second;
}

void ObjectUniverse::add_object(const pddl::TypedName& object) {
  const auto [it, inserted] = ids_.emplace(object.name, static_cast<ObjectId>(names_.size()));
  if (inserted) {
    names_.push_back(object.name);
    object_types_.emplace_back();
  }
  std::vector<std::uint32_t>& types = object_types_[it->second];
  if (object.types.empty()) {
    if (types.empty()) types.push_back(0);
    return;
  }
  for (const std::string& type : object.types) {
    const std::uint32_t t = type_id(type);
    if (std::find(types.begin(), types.end(), t) == types.end()) types.push_back(t);
  }
}

std::optional<ObjectId> ObjectUniverse::find(std::string_view name) const {
  const auto it = ids_.find(std::string(name));
  if (it == ids_.end()) return std::nullopt;
  return it->second;
}

bool ObjectUniverse::is_subtype(std::uint32_t type, std::uint32_t ancestor) const {
  const std::vector<std::uint32_t>& a = ancestors_[type];
  return std::find(a.begin(), a.end(), ancestor) != a.end();
}

bool ObjectUniverse::has_type(ObjectId object, const std::vector<std::string>& types) const {
  if (types.empty()) return true;
  for (const std::string& type : types) {
    const auto it = type_ids_.find(type);
    if (it == type_ids_.end()) continue;  // an undeclared type has no objects
    for (std::uint32_t declared : object_types_[object])
      if (is_subtype(declared, it->second)) return true;
  }
  return false;
}

std::vector<ObjectId> ObjectUniverse::objects_of(const std::vector<std::string>& types) const {
  std::vector<ObjectId> result;
  for (ObjectId o = 0; o < names_.size(); ++o)
    if (has_type(o, types)) result.push_back(o);
  return result;
}

std::string ObjectUniverse::declared_type(ObjectId object) const {
  const std::vector<std::uint32_t>& types = object_types_[object];
  if (types.size() == 1) return type_names_[types[0]];
  std::string text = "(either";
  for (std::uint32_t t : types) text += " " + type_names_[t];
  return text + ")";
}

}  // namespace artiplan::plan::detail
