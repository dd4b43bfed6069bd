// The frame loop (run::Runner) and exact restarts (dynamics::Simulation::checkpoint).
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "squirmers/run/identity.hpp"
#include "squirmers/run/runner.hpp"
#include "synthetic_table.hpp"

using namespace squirmers;

namespace {
dynamics::Scene tiny(dynamics::IntegratorKind integrator,
                     dynamics::SquirmingKind squirming = dynamics::SquirmingKind::Solitary) {
  dynamics::Scene s;
  s.squirming = squirming;
  // The run machinery on the paper's pairwise model: dt = 0.01 runs this scene without an
  // overlap (stokesian steps into one at t = 0.09).
  s.hydrodynamics = hydrodynamics::ModelKind::Pairwise;
  s.n = 8;
  s.c = 0.1;
  s.Sq = 1.0;
  s.beta = 5.0;
  s.J_sh = 1e-2;
  s.seed = 3;
  s.integrator = integrator;
  s.dt = 0.01;
  s.tol = 1e-6;
  return s;
}
run::Settings short_run() {
  run::Settings r;
  r.t_end = 0.4;
  r.average_from = 0.2;
  r.frame_interval = 0.05;
  return r;
}
void expect_same(const run::Frame& a, const run::Frame& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.step, b.step);
  // Bit for bit: the restarted run must repeat the same floating-point operations.
  EXPECT_TRUE((a.x.array() == b.x.array()).all());
  EXPECT_TRUE((a.e.array() == b.e.array()).all());
  EXPECT_TRUE((a.image.array() == b.image.array()).all());
  EXPECT_EQ(a.min_gap, b.min_gap);
  EXPECT_TRUE((a.polar_order.array() == b.polar_order.array()).all());
}
}  // namespace

class RestartTest
    : public ::testing::TestWithParam<std::tuple<dynamics::IntegratorKind, dynamics::SquirmingKind>> {};

TEST_P(RestartTest, ContinuingFromACheckpointRepeatsTheRunBitForBit) {
  const auto scene = tiny(std::get<0>(GetParam()), std::get<1>(GetParam()));
  // The table is used by the pairdb scenes only (the run file carries it: io::RunFile).
  const auto table = synthetic_table();
  run::Runner whole(scene, short_run(), table);
  std::vector<run::Frame> ref;
  while (!whole.done()) ref.push_back(whole.next_frame());
  ASSERT_EQ(ref.size(), 9u);
  // Every-pair R is indefinite for such configurations (benchmarks/results/r_definiteness.txt),
  // so the LU fallback and its streak (saved in the checkpoint) are exercised here.
  EXPECT_GT(whole.simulation().force_balance().model().timings().indefinite, 0);
  // Stop after frame 2: during the AB4 start (RK4 steps) for dt = 0.01, frame 2 at step 10 is
  // past it; also stop at frame 0 (history empty) to cover the empty memory.
  for (long stop : {0L, 2L, 5L}) {
    run::Runner first(scene, short_run(), table);
    for (long k = 0; k <= stop; ++k) first.next_frame();
    const dynamics::Checkpoint c = first.simulation().checkpoint();
    run::Runner second(scene, short_run(), table);
    second.restore(c, stop);
    for (long k = stop + 1; k < static_cast<long>(ref.size()); ++k) expect_same(second.next_frame(), ref[k]);
    EXPECT_TRUE(second.done());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Integrators, RestartTest,
    ::testing::Combine(::testing::Values(dynamics::IntegratorKind::AB4, dynamics::IntegratorKind::DoPri5),
                       ::testing::Values(dynamics::SquirmingKind::Solitary,
                                         dynamics::SquirmingKind::PairDB)),
    [](const auto& info) {
      return std::string(core::name(std::get<0>(info.param))) + "_" +
             core::name(std::get<1>(info.param));
    });

TEST(Runner, PairDBSceneUsesTheTableAndNamesItsIdentity) {
  const auto scene = tiny(dynamics::IntegratorKind::AB4, dynamics::SquirmingKind::PairDB);
  const auto table = synthetic_table();
  EXPECT_THROW(run::Runner(scene, short_run()), std::invalid_argument);  // no table
  run::Runner pair(scene, short_run(), table);
  run::Runner solitary(tiny(dynamics::IntegratorKind::AB4), short_run(), table);
  pair.next_frame();
  solitary.next_frame();
  // The pair corrections change the motion: after one frame the states differ.
  EXPECT_GT((pair.next_frame().x - solitary.next_frame().x).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(run::squirming_identity(scene, table->content_hash()),
            "pairdb sha256:" + table->content_hash());
  EXPECT_EQ(run::squirming_identity(tiny(dynamics::IntegratorKind::AB4), "x"), "solitary");
}

TEST(Runner, FramesAreAtWholeIntervalsAndImagesUnwrapThePositions) {
  run::Runner r(tiny(dynamics::IntegratorKind::AB4), short_run());
  while (!r.done()) {
    const run::Frame f = r.next_frame();
    // t_k = t0 + n·dt exactly in the integrator; k·interval agrees to round-off of n·dt.
    EXPECT_NEAR(f.t, 0.05 * static_cast<double>(f.index), 1e-12);
    EXPECT_EQ(f.step, 5 * f.index);
    const auto x = r.simulation().state().x;
    for (int i = 0; i < 8; ++i) {
      const core::Vec3 back = f.x.row(i).transpose() + f.edges.transpose() * f.image.row(i).cast<double>().transpose();
      // unwrapped = wrapped + image·edges up to the round-off of the wrap (|x| < 100 a).
      EXPECT_LT((back - x.row(i).transpose()).norm(), 1e-12);
      EXPECT_NEAR(f.e.row(i).norm(), 1.0, 1e-15);
    }
  }
  EXPECT_THROW(r.next_frame(), std::logic_error);
}

TEST(Settings, RejectsBadValuesNamingTheKey) {
  const auto scene = tiny(dynamics::IntegratorKind::AB4);
  auto expect_message = [&](run::Settings s, const char* key) {
    try {
      s.validate(scene);
      FAIL() << "no error for " << key;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  run::Settings s = short_run();
  s.t_end = -1;
  expect_message(s, "t_end");
  s = short_run();
  s.frame_interval = 0.03;  // 0.4 / 0.03 is not whole
  expect_message(s, "frame_interval");
  s = short_run();
  s.frame_interval = 0.005;  // half a step
  s.t_end = 0.4;
  expect_message(s, "frame_interval");
  s = short_run();
  s.average_from = 1.0;
  expect_message(s, "average_from");
  s = short_run();
  s.restart_every = 0;
  expect_message(s, "restart_every");
}

TEST(Runner, RestoreStateGoesOnWithAnotherStep) {
  // A resume with a smaller step (after a stop): the restart state of frame 2 at dt = 0.01,
  // continued at dt = 0.005 with the integrator started afresh (the AB4 history of the
  // old step would be wrong for the new one).
  auto scene = tiny(dynamics::IntegratorKind::AB4);
  run::Runner first(scene, short_run());
  for (int k = 0; k <= 2; ++k) first.next_frame();
  const dynamics::Checkpoint c = first.simulation().checkpoint();
  ASSERT_EQ(c.integrator.vectors.size(), 4u);  // past the start: the memory is in use
  scene.dt = 0.005;
  run::Runner second(scene, short_run());
  const dynamics::IntegratorMemory fresh = second.simulation().checkpoint().integrator;
  second.restore_state(c, 2);
  const dynamics::Checkpoint d = second.simulation().checkpoint();
  EXPECT_TRUE((d.state.x.array() == c.state.x.array()).all());
  EXPECT_EQ(d.state.t, c.state.t);
  EXPECT_EQ(d.state.step, c.state.step);
  EXPECT_EQ(d.min_gap_seen, c.min_gap_seen);
  EXPECT_EQ(d.factorisation_state, c.factorisation_state);
  EXPECT_EQ(d.integrator.scalars, fresh.scalars);
  EXPECT_TRUE(d.integrator.vectors.empty());
  const run::Frame f = second.next_frame();
  EXPECT_EQ(f.index, 3);
  EXPECT_EQ(f.step - c.state.step, 10);  // frame_interval 0.05 in steps of 0.005
  EXPECT_NEAR(f.t, 0.15, 1e-12);
  EXPECT_THROW(second.restore_state(c, 2), std::logic_error);  // only before the first frame
}

TEST(Runner, RestoreRejectsAForeignCheckpoint) {
  run::Runner a(tiny(dynamics::IntegratorKind::AB4), short_run());
  a.next_frame();
  a.next_frame();
  auto c = a.simulation().checkpoint();
  run::Runner b(tiny(dynamics::IntegratorKind::DoPri5), short_run());
  EXPECT_THROW(b.restore(c, 1), std::invalid_argument);
  c.state.x.conservativeResize(4, 3);
  EXPECT_THROW(a.restore(c, 1), std::invalid_argument);
  EXPECT_THROW(a.restore(a.simulation().checkpoint(), 99), std::invalid_argument);
}
