// The run file's definition without HDF5 (docs/runfile.md): the format version, the
// time-dependent elements with their per-frame shapes, and how /parameters/scene's
// attributes map to a Scene. Both writers use it: io/run_file.cpp (the HDF5 C library, for
// squirmers-run) and python/squirmers/runfile.py (h5py, through the bindings), so the
// layout is written down once and `pip install .` needs no HDF5 development package.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "squirmers/dynamics/scene_fields.hpp"
#include "squirmers/run/runner.hpp"

namespace squirmers::run {

// 2: scene.squirming and /parameters/pairdb.
constexpr std::int64_t kRunFileFormat = 2;

// What a frame of an element holds (H5MD value/step/time; value's per-frame shape).
enum class ElementShape { Particles3, Box3x3, Scalar, Vector3, StressPieces };

struct Element {
  const char* path;    // e.g. "particles/all/position"
  ElementShape shape;
  bool integer;        // int64 (image counts); float64 otherwise
  // Which runs carry it: recorded only on request ("orientation", "image"), only in a
  // periodic box (the box edges), only with the stress evaluated per frame.
  const char* record;  // the [run] record entry that asks for it, or "" (always)
  bool periodic_only;
  bool stress_only;
};

const std::array<Element, 10>& run_elements();
// The per-frame shape of `e` with n particles: (n, 3), (3, 3), (), (3,) or (7, 3, 3).
std::vector<std::int64_t> frame_shape(const Element& e, long n);
// The elements a run file holds, in run_elements() order.
std::vector<Element> elements_for(const std::vector<std::string>& record, bool periodic, bool stress);

// The value of element `e` in frame `f`, row-major in its frame_shape, as float64 (the
// image counts are small integers, exact). Both writers append exactly this.
std::vector<double> frame_value(const Frame& f, const Element& e);

// The scene of /parameters/scene from its attribute record (name, value) (positions and
// orientations from its datasets). Fields missing from the record keep Scene{}'s default
// (files written before a key existed: flow = shear, hydrodynamics = pairwise, r_lub and
// ewald_tol their defaults), except the repulsion: both writers record J_sh or J_sq always
// (dynamics::scene_record), so a record with neither is from an earlier writer, which wrote
// neither for no repulsion; it reads as J_sh = 0 (J_sq = 0 in still fluid).
dynamics::Scene scene_from_record(const std::vector<std::pair<std::string, dynamics::FieldValue>>& record);

}  // namespace squirmers::run
