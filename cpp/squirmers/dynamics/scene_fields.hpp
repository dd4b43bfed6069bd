// The scene's fields as one table (issue 12): name, kind, choices, doc, and access by name.
// Everything that names a scene key reads this table: the Python Scene class (its fields,
// defaults and docs), the TOML scene files (the type each key takes), and the run files'
// /parameters/scene attributes (io/run_file.cpp and python/squirmers/runfile.py, through
// run/run_layout.hpp). The defaults are those of `Scene{}` (read through the table), and
// Scene::validate is the one place the ranges are checked.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "squirmers/core/names.hpp"
#include "squirmers/dynamics/scene.hpp"

namespace squirmers::dynamics {

// Integer: n, seed. Number: a double. OptionalNumber: a double or absent (std::monostate).
// Choice: one of `choices` (an enumeration's core::Names). Vector3: gravity. Rows: an
// (n, 3) array (explicit start; empty: absent).
enum class FieldKind { Integer, Number, OptionalNumber, Choice, Vector3, Rows };

}  // namespace squirmers::dynamics

namespace squirmers::core {
template <>
struct Names<dynamics::FieldKind> {
  static constexpr const char* key = "kind";
  static constexpr std::array<std::pair<dynamics::FieldKind, const char*>, 6> table{
      {{dynamics::FieldKind::Integer, "integer"},
       {dynamics::FieldKind::Number, "number"},
       {dynamics::FieldKind::OptionalNumber, "optional"},
       {dynamics::FieldKind::Choice, "choice"},
       {dynamics::FieldKind::Vector3, "vector3"},
       {dynamics::FieldKind::Rows, "rows"}}};
};
}  // namespace squirmers::core

namespace squirmers::dynamics {

using FieldValue = std::variant<std::monostate, std::int64_t, double, std::string, core::Vec3, core::RowMatX3>;

struct SceneField {
  std::string name;
  FieldKind kind;
  std::vector<std::string> choices;  // Choice only
  std::string doc;                   // meaning, units and allowed range
  std::function<FieldValue(const Scene&)> get;
  // Throws std::invalid_argument naming the field when the value has the wrong kind (a
  // number for a choice), is not one of the choices, or does not fit (n beyond int, seed < 0).
  std::function<void(Scene&, const FieldValue&)> set;
};

// In the order the scene files and run files write them.
const std::vector<SceneField>& scene_fields();
// The field named `name`; std::invalid_argument "unknown scene key: ..." otherwise.
const SceneField& scene_field(const std::string& name);

// The scene as written to files: every field that has a value, in table order, with the
// baseline repulsion (Scene::J_sh/J_sq both absent) written out as the key it means, so that
// the record reads back the same with any later default. Absent optionals are left out.
std::vector<std::pair<std::string, FieldValue>> scene_record(const Scene& scene);

}  // namespace squirmers::dynamics
