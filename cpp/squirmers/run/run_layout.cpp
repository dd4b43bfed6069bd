#include "squirmers/run/run_layout.hpp"

#include <algorithm>
#include <stdexcept>

#include "squirmers/stress/rheometer.hpp"

namespace squirmers::run {

const std::array<Element, 10>& run_elements() {
  using S = ElementShape;
  static const std::array<Element, 10> elements{{
      {"particles/all/position", S::Particles3, false, "", false, false},
      {"particles/all/image", S::Particles3, true, "image", false, false},
      {"particles/all/orientation", S::Particles3, false, "orientation", false, false},
      {"particles/all/box/edges", S::Box3x3, false, "", true, false},
      {"observables/min_gap", S::Scalar, false, "", false, false},
      {"observables/lees_edwards_offset", S::Scalar, false, "", false, false},
      {"observables/polar_order", S::Vector3, false, "", false, false},
      {"observables/stress_pieces", S::StressPieces, false, "", false, true},
      {"observables/velocity", S::Vector3, false, "", false, true},
      {"observables/angular_velocity", S::Vector3, false, "", false, true},
  }};
  return elements;
}

std::vector<std::int64_t> frame_shape(const Element& e, long n) {
  switch (e.shape) {
    case ElementShape::Particles3: return {n, 3};
    case ElementShape::Box3x3: return {3, 3};
    case ElementShape::Scalar: return {};
    case ElementShape::Vector3: return {3};
    case ElementShape::StressPieces: return {stress::kNumPieces, 3, 3};
  }
  return {};
}

std::vector<Element> elements_for(const std::vector<std::string>& record, bool periodic, bool stress) {
  std::vector<Element> out;
  for (const Element& e : run_elements()) {
    if (*e.record && std::find(record.begin(), record.end(), e.record) == record.end()) continue;
    if (e.periodic_only && !periodic) continue;
    if (e.stress_only && !stress) continue;
    out.push_back(e);
  }
  return out;
}

std::vector<double> frame_value(const Frame& f, const Element& e) {
  const std::string p = e.path;
  auto flat = [](const auto& m) {  // Eigen row-major storage, or a 3-vector
    return std::vector<double>(m.data(), m.data() + m.size());
  };
  if (p == "particles/all/position") return flat(f.x);
  if (p == "particles/all/image") return std::vector<double>(f.image.data(), f.image.data() + f.image.size());
  if (p == "particles/all/orientation") return flat(f.e);
  if (p == "particles/all/box/edges") {  // rows: the box vectors
    std::vector<double> m(9);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[3 * i + j] = f.edges(i, j);
    return m;
  }
  if (p == "observables/min_gap") return {f.min_gap};
  if (p == "observables/lees_edwards_offset") return {f.offset};
  if (p == "observables/polar_order") return flat(f.polar_order);
  if (p == "observables/stress_pieces") return flat(f.pieces);
  if (p == "observables/velocity") return flat(f.U);
  if (p == "observables/angular_velocity") return flat(f.W);
  throw std::logic_error("frame_value: no element " + p);
}

dynamics::Scene scene_from_record(const std::vector<std::pair<std::string, dynamics::FieldValue>>& record) {
  dynamics::Scene s;
  bool repulsion = false;
  for (const auto& [name, value] : record) {
    dynamics::scene_field(name).set(s, value);
    repulsion = repulsion || name == "J_sh" || name == "J_sq";
  }
  if (!repulsion) (s.sheared() ? s.J_sh : s.J_sq) = 0.0;
  return s;
}

}  // namespace squirmers::run
