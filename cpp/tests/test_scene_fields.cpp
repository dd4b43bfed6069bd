// The scene's one field table (dynamics/scene_fields.hpp), the run file's layout
// (run/run_layout.hpp) and the one frame loop (run/drive.hpp) over an in-memory store.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "squirmers/dynamics/scene_fields.hpp"
#include "squirmers/run/drive.hpp"
#include "squirmers/run/identity.hpp"
#include "squirmers/run/run_layout.hpp"

using namespace squirmers;
using dynamics::FieldValue;
using dynamics::Scene;

namespace {
// A scene with every field away from its default (valid: unbounded, explicit start).
Scene every_field_changed() {
  Scene s;
  s.n = 2;
  s.c = 0.05;
  s.domain = dynamics::DomainKind::Unbounded;
  s.flow = dynamics::FlowKind::Mixed;
  s.flow_parameter = -0.25;
  s.Sq = 2.0;
  s.beta = -1.5;
  s.squirming = dynamics::SquirmingKind::Solitary;
  s.G_bh = 3.0;
  s.gravity = core::Vec3(0.0, -1.0, 0.0);
  s.J_sq = 0.25;
  s.alpha2 = 500.0;
  s.seed = 17;
  s.initial = dynamics::InitialKind::Explicit;
  s.initial_min_gap = 0.5;
  s.positions.resize(2, 3);
  s.positions << 0, 0, 0, 4, 0, 0;
  s.orientations.resize(2, 3);
  s.orientations << 1, 0, 0, 0, 1, 0;
  s.integrator = dynamics::IntegratorKind::DoPri5;
  s.dt = 2e-3;
  s.tol = 1e-7;
  s.solver = hydrodynamics::SolverKind::Dense;
  s.solver_tol = 1e-8;
  s.hydrodynamics = hydrodynamics::ModelKind::Lubrication;
  s.r_lub = 3.5;
  s.ewald_tol = 1e-5;
  s.cutoff = box::kNoCutoff;  // lubrication takes no cutoff: the default is kept
  return s;
}

std::map<std::string, FieldValue> record_map(const Scene& s) {
  std::map<std::string, FieldValue> out;
  for (auto& [k, v] : dynamics::scene_record(s)) out.emplace(k, v);
  return out;
}
}  // namespace

TEST(SceneFields, DefaultsAreThePapersBaseline) {
  // Ishikawa & Pedley 2007 §3: N = 64, c = 0.1, Sq = 1, beta = 5, J_sh = 1e-2, alpha2 = 1000.
  const Scene s;
  EXPECT_NO_THROW(s.validate());
  EXPECT_EQ(s.n, 64);
  EXPECT_EQ(s.c, 0.1);
  EXPECT_EQ(s.Sq, 1.0);
  EXPECT_EQ(s.beta, 5.0);
  EXPECT_EQ(s.alpha1(), 1e-2);
  EXPECT_EQ(s.alpha2, 1000.0);
  // In still fluid the baseline repulsion is J_sq = 1e-2: alpha1 = (2/3) B1 J_sq, B1 = 1.
  Scene still;
  still.Sq = INFINITY;
  EXPECT_NO_THROW(still.validate());
  EXPECT_DOUBLE_EQ(still.alpha1(), 2.0 / 3.0 * 1e-2);
  // J_sh = 0 switches it off (negative control: the default is not zero).
  Scene off;
  off.J_sh = 0.0;
  EXPECT_EQ(off.alpha1(), 0.0);
}

TEST(SceneFields, EveryFieldReadsBackThroughTheTable) {
  // Set every field of a default scene from a changed one's values by name: the copy equals
  // the changed scene in every field, so the table misses none that validate() or the
  // engine reads (a field the table lacked would keep its default and differ here).
  const Scene changed = every_field_changed();
  ASSERT_NO_THROW(changed.validate());
  Scene copy;
  for (const auto& f : dynamics::scene_fields()) f.set(copy, f.get(changed));
  const auto want = record_map(changed), got = record_map(copy);
  EXPECT_EQ(got.size(), want.size());
  for (const auto& [k, v] : want) {
    const auto& w = got.at(k);
    if (const auto* a = std::get_if<core::RowMatX3>(&v)) {
      EXPECT_TRUE((a->array() == std::get<core::RowMatX3>(w).array()).all()) << k;
    } else if (const auto* g = std::get_if<core::Vec3>(&v)) {
      EXPECT_TRUE((g->array() == std::get<core::Vec3>(w).array()).all()) << k;
    } else {
      EXPECT_TRUE(v == w) << k;
    }
  }
  // Each field of the changed scene differs from the default, except the ones given their
  // default on purpose (cutoff) and the absent optionals (control: the test sees changes).
  const auto base = record_map(Scene{});
  std::set<std::string> same;
  for (const auto& [k, v] : want)
    if (base.count(k) && !std::holds_alternative<core::RowMatX3>(v) && !std::holds_alternative<core::Vec3>(v) &&
        base.at(k) == v)
      same.insert(k);
  EXPECT_EQ(same, std::set<std::string>{"cutoff"});
}

TEST(SceneFields, WrongKindsAndChoicesAreNamed) {
  Scene s;
  const auto message = [&](const char* name, const FieldValue& v) {
    try {
      dynamics::scene_field(name).set(s, v);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("domain", std::string("box")), "domain must be one of periodic, unbounded; got 'box'");
  EXPECT_EQ(message("c", std::string("0.1")), "c must be a number");
  EXPECT_EQ(message("seed", std::int64_t{-1}), "seed must be >= 0, got -1");
  EXPECT_EQ(message("n", std::int64_t{0}), "n must lie in [1, 10000000], got 0");
  EXPECT_EQ(message("n", std::int64_t{8}), "no error");  // control
  EXPECT_THROW(dynamics::scene_field("sq"), std::invalid_argument);
}

TEST(SceneFields, TheRecordWritesTheBaselineRepulsionOut) {
  auto rec = record_map(Scene{});
  ASSERT_TRUE(rec.count("J_sh"));
  EXPECT_EQ(std::get<double>(rec.at("J_sh")), 1e-2);
  EXPECT_FALSE(rec.count("J_sq"));
  EXPECT_FALSE(rec.count("G_bh"));  // absent optionals are left out
  Scene still;
  still.Sq = INFINITY;
  rec = record_map(still);
  EXPECT_FALSE(rec.count("J_sh"));
  EXPECT_EQ(std::get<double>(rec.at("J_sq")), 1e-2);
}

TEST(RunLayout, SceneFromRecordRoundTripsAndReadsOldFilesWithoutRepulsion) {
  const Scene changed = every_field_changed();
  const Scene back = run::scene_from_record(dynamics::scene_record(changed));
  EXPECT_EQ(record_map(back).size(), record_map(changed).size());
  EXPECT_EQ(back.alpha1(), changed.alpha1());
  EXPECT_EQ(back.seed, 17u);
  // A record from a writer before J was always written, without J: no repulsion (a default
  // scene would have the baseline's: the control).
  auto rec = dynamics::scene_record(Scene{});
  rec.erase(std::remove_if(rec.begin(), rec.end(), [](const auto& kv) { return kv.first == "J_sh"; }), rec.end());
  EXPECT_EQ(run::scene_from_record(rec).alpha1(), 0.0);
  EXPECT_EQ(Scene{}.alpha1(), 1e-2);
}

TEST(RunLayout, ElementsForARun) {
  auto paths = [](const std::vector<run::Element>& es) {
    std::vector<std::string> out;
    for (const auto& e : es) out.emplace_back(e.path);
    return out;
  };
  const auto all = run::elements_for({"position", "orientation", "image"}, true, true);
  EXPECT_EQ(all.size(), 10u);
  const auto bare = paths(run::elements_for({"position"}, false, false));
  EXPECT_EQ(bare, (std::vector<std::string>{"particles/all/position", "observables/min_gap",
                                            "observables/lees_edwards_offset", "observables/polar_order"}));
  EXPECT_EQ(run::frame_shape(all[0], 5), (std::vector<std::int64_t>{5, 3}));
  EXPECT_EQ(run::frame_shape(all[7], 5), (std::vector<std::int64_t>{7, 3, 3}));
}

namespace {
// A run store in memory: frames and the current restart state, as a run file holds them.
class MemoryStore : public run::RunStore {
 public:
  std::vector<run::Frame> frames;
  std::optional<run::Restart> current;
  std::optional<double> dt;
  std::optional<run::Restart> restart() override { return current; }
  void truncate(long n) override { frames.resize(static_cast<std::size_t>(n)); }
  void append(const run::Frame& f) override { frames.push_back(f); }
  void write_restart(const dynamics::Checkpoint& c, long frame) override { current = run::Restart{c, frame}; }
  void write_dt(double d) override { dt = d; }
};

Scene small_run_scene() {
  Scene s;
  // The run machinery on the paper's pairwise model: dt = 0.01 runs this scene without an
  // overlap (stokesian steps into one at t = 0.09).
  s.hydrodynamics = hydrodynamics::ModelKind::Pairwise;
  s.n = 8;
  s.squirming = dynamics::SquirmingKind::Solitary;
  s.seed = 3;
  s.dt = 0.01;
  return s;
}

run::Settings small_settings() {
  run::Settings r;
  r.t_end = 0.3;
  r.average_from = 0.1;
  r.frame_interval = 0.05;
  r.restart_every = 2;
  r.stress = false;
  return r;
}
}  // namespace

TEST(Drive, AStoppedRunResumesToTheUninterruptedOneBitForBit) {
  MemoryStore whole;
  run::Runner a(small_run_scene(), small_settings());
  EXPECT_EQ(run::drive(a, whole), 7);
  ASSERT_EQ(whole.frames.size(), 7u);
  ASSERT_TRUE(whole.current);
  EXPECT_EQ(whole.current->frame, 6);  // the last frame always has its restart state
  // Stopped after 4 frames (0-3): restart states at frames 0 and 2 only, so the resume cuts
  // frame 3 and recomputes it.
  MemoryStore parts;
  run::Runner b(small_run_scene(), small_settings());
  run::DriveOptions stop;
  stop.stop_after = 4;
  EXPECT_EQ(run::drive(b, parts, stop), 4);
  EXPECT_EQ(parts.current->frame, 2);
  run::Runner c(small_run_scene(), small_settings());
  std::vector<double> seen;
  run::DriveOptions rest;
  rest.progress = [&](double t, double t_end) {
    EXPECT_EQ(t_end, 0.3);
    seen.push_back(t);
  };
  EXPECT_EQ(run::drive(c, parts, rest), 4);  // frames 3-6
  ASSERT_EQ(parts.frames.size(), 7u);
  EXPECT_EQ(seen.size(), 4u);
  for (std::size_t k = 0; k < 7; ++k) {
    EXPECT_EQ(parts.frames[k].step, whole.frames[k].step);
    EXPECT_TRUE((parts.frames[k].x.array() == whole.frames[k].x.array()).all()) << k;
  }
  // Control: another seed's run differs, so equality above is not vacuous.
  Scene other = small_run_scene();
  other.seed = 4;
  MemoryStore different;
  run::Runner d(other, small_settings());
  run::drive(d, different);
  EXPECT_FALSE((different.frames[6].x.array() == whole.frames[6].x.array()).all());
}

TEST(Drive, IdentityMismatchesAreNamed) {
  const Scene s = small_run_scene();
  const auto message = [&](const std::string& resistance, const std::string& model) {
    try {
      run::check_identity("r.h5", resistance, model, s, nullptr);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(run::resistance_identity(), "solitary"), "no error");  // control
  EXPECT_EQ(message("table old", "solitary").find("r.h5: database resistance is 'table old'"), 0u);
  EXPECT_EQ(message(run::resistance_identity(), "pairdb sha256:x")
                .find("r.h5: database squirming_model is 'pairdb sha256:x' but the scene"),
            0u);
}
