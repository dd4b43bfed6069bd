// The engine with squirming = pairdb (dynamics/squirming_model.hpp): the force balance's
// squirming forces are the pair database's pair moments (squirming.md §3), the scene's
// choice is honoured everywhere, and a missing table is a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "squirmers/core/sha256.hpp"
#include "squirmers/dynamics/gap_jacobian.hpp"
#include "squirmers/dynamics/simulation.hpp"
#include "squirmers/hydrodynamics/pair/default_resistance.hpp"
#include "squirmers/stress/rheometer.hpp"
#include "synthetic_table.hpp"

using namespace squirmers;
using core::RowMatX3;
using core::Vec3;
using dynamics::Scene;
using dynamics::Simulation;
using dynamics::SquirmingKind;

namespace {
// Two squirmers in still fluid, unbounded, no gravity or repulsion: the right-hand side of
// the force balance is F_sq alone.
Scene pair_scene(const Vec3& x2) {
  Scene s;
  s.hydrodynamics = hydrodynamics::ModelKind::Pairwise;  // F_sq is the table's pair moments
  s.n = 2;
  s.domain = dynamics::DomainKind::Unbounded;
  s.Sq = INFINITY;
  s.beta = 5.0;
  s.J_sq = 0.0;  // no repulsion
  s.initial = dynamics::InitialKind::Explicit;
  s.positions.resize(2, 3);
  s.positions.row(0) << 0.1, -0.2, 0.3;
  s.positions.row(1) = s.positions.row(0) + x2.transpose();
  s.orientations.resize(2, 3);
  s.orientations.row(0) = Vec3(1.0, 2.0, -0.5).normalized().transpose();
  s.orientations.row(1) = Vec3(-0.3, 0.4, 1.0).normalized().transpose();
  return s;
}
}  // namespace

TEST(PairDBScene, ForceBalanceGetsThePairMomentsOfTheTable) {
  const auto table = synthetic_table();
  // Gaps inside the grid, below it (lubrication form) and beyond it (tail).
  for (const Vec3 dx : {Vec3(2.3, 0.4, -0.2), Vec3(0.0, 2.004, 0.0), Vec3(7.0, -8.0, 9.0)}) {
    const Scene s = pair_scene(dx);
    Simulation sim(s, table);
    RowMatX3 U, W;
    sim.velocities(U, W);
    const Eigen::VectorXd& rhs = sim.force_balance().rhs();
    const auto p = pairdb::pair_moments(*table, s.positions.row(0).transpose(),
                                        s.positions.row(1).transpose(),
                                        s.orientations.row(0).transpose(),
                                        s.orientations.row(1).transpose(), s.B1(), s.B2());
    // The engine sums solitary + (pair − solitary) + partner terms, pair_moments pair +
    // partner: the same terms in another order, so they agree to rounding of sums of
    // magnitude ≤ 4π·B2·max|X| ≈ 1e3: 1e-12 absolute.
    for (int i = 0; i < 2; ++i) {
      EXPECT_LT((rhs.segment<3>(6 * i) - p[i].force).norm(), 1e-12) << dx.transpose();
      EXPECT_LT((rhs.segment<3>(6 * i + 3) - p[i].torque).norm(), 1e-12) << dx.transpose();
    }
    // And the stress evaluator's held stresslets S_sq are the pair's stresslets.
    stress::StressEvaluator ev = stress::make_evaluator(s, table);
    const stress::ParticleStress ps = ev.evaluate(s.positions, s.orientations, 0.0);
    for (int i = 0; i < 2; ++i) {
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> S(ps.squirm.row(i).data());
      EXPECT_LT((S - p[i].stresslet).cwiseAbs().maxCoeff(), 1e-12) << dx.transpose();
    }
    // The solitary choice ignores the table: F = 4π B1 e, no torque.
    Scene sol = s;
    sol.squirming = SquirmingKind::Solitary;
    Simulation solitary(sol, table);
    solitary.velocities(U, W);
    for (int i = 0; i < 2; ++i)
      EXPECT_LT((solitary.force_balance().rhs().segment<3>(6 * i) -
                 4 * M_PI * s.B1() * s.orientations.row(i).transpose()).norm(), 1e-13);
  }
}

TEST(PairDBScene, NeedsATableOnlyWhenItSquirms) {
  Scene s = pair_scene(Vec3(3, 0, 0));
  try {
    Simulation sim(s);
    FAIL() << "no error without a table";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("squirming = pairdb"), std::string::npos) << e.what();
  }
  EXPECT_THROW(stress::make_evaluator(s), std::invalid_argument);
  EXPECT_TRUE(s.uses_pair_table());
  s.Sq = 0.0;  // inert: no squirming, no table needed
  s.J_sq.reset();  // J_sq needs Sq > 0: the baseline repulsion instead
  EXPECT_FALSE(s.uses_pair_table());
  EXPECT_NO_THROW(Simulation{s});
  s.Sq = 1.0;
  s.squirming = SquirmingKind::Solitary;
  EXPECT_NO_THROW(Simulation{s});
  EXPECT_STREQ(core::name(SquirmingKind::PairDB), "pairdb");
}

TEST(PairDBScene, ContentHashIsTheSha256OfTheArrays) {
  // FIPS 180-4 test vectors (one block, two blocks).
  EXPECT_EQ(core::sha256_hex("abc", 3),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const std::string two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  EXPECT_EQ(core::sha256_hex(two.data(), two.size()),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(core::sha256_hex("", 0),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const auto a = synthetic_table();
  EXPECT_EQ(a->content_hash(), synthetic_table()->content_hash());
  EXPECT_EQ(a->content_hash().size(), 64u);
}

TEST(GapJacobian, RateIsTheEnginesRelaxationOfAPairGap) {
  // For N = 2 the engine (pairwise model: exact two-sphere resistance, the pair table's
  // squirming, repulsion) is the isolated pair the gap Jacobian solves: λ = ∂ṙ/∂r equals
  // the central difference of the engine's ṙ = d·(U_j − U_i) at fixed orientations. Both
  // use the same 2e-3 ε steps: agreement to rounding of a difference of ṙ ~ 1 over 2e-3 ε,
  // 1e-6 relative. The negative control: dropping the repulsion changes λ where it acts
  // (α2ε ≤ 3; at ε = 0.05 it is e^{−50} and λ is the squirming's alone).
  dynamics::Scene s = pair_scene(Vec3(2.002, 0.0, 0.0));
  s.J_sq = 1e-2;
  s.alpha2 = 1000.0;
  s.orientations.row(0) << 1.0, 0.0, 0.0;  // head-on
  s.orientations.row(1) << -1.0, 0.0, 0.0;
  const auto table = synthetic_table();
  const auto squirm = dynamics::squirming_model(s, table);
  const dynamics::GapJacobian jac(hydrodynamics::default_resistance(), squirm, s.forcing(), 0.1);
  for (double gap : {1e-4, 3e-3, 0.05}) {
    const double r = 2.0 + gap, h = 1e-3 * gap;
    const Vec3 d(1.0, 0.0, 0.0);
    auto rdot = [&](double rr) {
      dynamics::Scene sc = s;
      sc.positions.row(1) = sc.positions.row(0) + rr * d.transpose();
      Simulation sim(sc, table);
      RowMatX3 U, W;
      sim.velocities(U, W);
      return d.dot((U.row(1) - U.row(0)).transpose());
    };
    const double engine = (rdot(r + h) - rdot(r - h)) / (2 * h);
    const double lambda = jac.rate(r, d, Vec3(1, 0, 0), Vec3(-1, 0, 0));
    EXPECT_NEAR(lambda, engine, 1e-6 * std::abs(engine)) << "gap " << gap;
    if (gap > 0.01) continue;
    forcing::Forcing no_rep = s.forcing();
    no_rep.alpha1 = 0.0;
    const dynamics::GapJacobian bare(hydrodynamics::default_resistance(), squirm, no_rep, 0.1);
    EXPECT_GT(std::abs(bare.rate(r, d, Vec3(1, 0, 0), Vec3(-1, 0, 0)) - lambda), 1e-3 * std::abs(lambda))
        << "gap " << gap;
  }
}

TEST(GapJacobian, ManyBodyTermsFollowTheEngineInAThreeSphereCluster) {
  // Three inert spheres with repulsion in simple shear, in a chain along the compressional
  // axis (1, −1, 0)/√2: a doublet at gap 1e-4 and a third sphere 2e-3 behind it. The
  // engine's Jacobian along the doublet's gap direction w (both spheres moved apart by
  // ±1e-3 of the gap, central difference of U) against J w of the gap Jacobian with the
  // suspension's mobility (many-body terms) and without (isolated pairs).
  const Vec3 d = Vec3(1.0, -1.0, 0.0).normalized();
  Scene s = pair_scene(2.0001 * d);
  s.n = 3;
  s.Sq = 0.0;
  s.J_sq.reset();  // pair_scene's no-repulsion key is the still-fluid one
  s.J_sh = 1e-2;
  s.alpha2 = 1000.0;
  s.positions.conservativeResize(3, 3);
  s.orientations.conservativeResize(3, 3);
  s.positions.row(2) = s.positions.row(1) + 2.002 * d.transpose();
  s.orientations.row(2) << 0.0, 0.0, 1.0;
  const auto table = synthetic_table();
  const auto squirm = dynamics::squirming_model(s, table);
  const dynamics::GapJacobian jac(hydrodynamics::default_resistance(), squirm, s.forcing(), 0.1);
  auto velocities = [&](const RowMatX3& x) {
    Scene sc = s;
    sc.positions = x;
    Simulation sim(sc, table);
    RowMatX3 U, W;
    sim.velocities(U, W);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(18);  // ẋ = U* + u∞(x), u∞ = y x̂ (γ̇ = 1)
    for (int i = 0; i < 3; ++i) f.segment<3>(3 * i) = U.row(i).transpose() + Vec3(x(i, 1), 0, 0);
    return f;
  };
  const Eigen::VectorXd f = velocities(s.positions);
  Simulation sim(s, table);
  auto& balance = sim.force_balance();
  const box::Lattice lattice = balance.domain().lattice(0.0);
  const dynamics::GapJacobian::Mobility mobility = [&](const Eigen::MatrixXd& B, Eigen::MatrixXd& U) {
    balance.prepare(s.positions, s.orientations, lattice);
    balance.model().solve(B, U);
  };
  const auto many = jac(s.positions, s.orientations, lattice, &f, &mobility);
  const auto iso = jac(s.positions, s.orientations, lattice, &f);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(18);
  w.segment<3>(0) = -d;
  w.segment<3>(3) = d;
  const double h = 1e-3 * 1e-4 / 2;  // each sphere moves by h: the gap by 2h
  RowMatX3 xp = s.positions, xm = s.positions;
  for (int k = 0; k < 6; ++k) {
    xp(k / 3, k % 3) += h * w[k];
    xm(k / 3, k % 3) -= h * w[k];
  }
  const Eigen::VectorXd engine = ((velocities(xp) - velocities(xm)) / (2 * h)).head(9);
  auto apply = [&](const std::vector<dynamics::RankOneTerm>& terms) {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(18);
    for (const auto& t : terms) {
      double wv = 0.0;
      for (const auto& [i, v] : t.w) wv += v * w[i];
      if (t.u.size() > 0)
        out += t.scale * wv * t.u;
      else
        for (const auto& [i, v] : t.w) out[i] += t.scale * wv * v;
    }
    return Eigen::VectorXd(out.head(9));
  };
  const double e_many = (apply(many) - engine).norm() / engine.norm();
  const double e_iso = (apply(iso) - engine).norm() / engine.norm();
  // Measured: many-body 0.068, isolated 0.50 (it moves the third sphere the wrong way:
  // +2.6 against the engine's −0.72 along d). The many-body remainder is what J leaves out
  // by design, the non-stiff shear gradient ∂u∞/∂x (the engine's 6.0 against 5.3 in x): a
  // bound of 0.15 (2× the measurement), and the isolated terms, the negative control, above
  // 0.3.
  EXPECT_LT(e_many, 0.15);
  EXPECT_GT(e_iso, 0.3);
}
