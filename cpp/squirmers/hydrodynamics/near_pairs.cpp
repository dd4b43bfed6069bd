#include "squirmers/hydrodynamics/near_pairs.hpp"

#include "squirmers/hydrodynamics/pair/far_pair_table.hpp"

namespace squirmers::hydrodynamics {

using core::Mat3;
using core::Vec3;
using Eigen::MatrixXd;
using Eigen::VectorXd;

NearPairs make_near_pairs(const box::PairList& pairs, double r_lub, const ResistanceFunctions* exact,
                     bool far_blocks, bool delta_blocks) {
  NearPairs out;
  for (const auto& p : pairs) {
    if (!(p.r < r_lub)) continue;
    out.pairs.push_back(p);
    out.far_scalars.push_back(far_pair_table()(p.r));
    if (exact) out.exact.push_back((*exact)(p.r));
  }
  add_near_blocks(out, far_blocks, delta_blocks && exact);
  return out;
}

void add_near_blocks(NearPairs& near, bool far_blocks, bool delta_blocks) {
  if (delta_blocks && near.exact.size() != near.pairs.size())
    throw std::invalid_argument("the near pairs' R2B − R2B∞ blocks need the exact scalars");
  const bool far_wanted = far_blocks && near.far.empty();
  const bool delta_wanted = delta_blocks && near.delta.empty();
  for (size_t k = 0; k < near.pairs.size() && (far_wanted || delta_wanted); ++k) {
    const auto& p = near.pairs[k];
    const Vec3 d = p.rij / p.r;
    const Mat22 far = far_wanted || near.far.empty() ? pair_grand(near.far_scalars[k], d) : near.far[k];
    if (far_wanted) near.far.push_back(far);
    if (delta_wanted) near.delta.push_back(pair_grand(near.exact[k], d) - far);
  }
}

void add_pair_block(const box::Pair& p, const Mat22& b, MatrixXd& g) {
  constexpr int K = kGrand;
  g.block<K, K>(K * p.i, K * p.i) += b.block<K, K>(0, 0);
  g.block<K, K>(K * p.i, K * p.j) += b.block<K, K>(0, K);
  g.block<K, K>(K * p.j, K * p.i) += b.block<K, K>(K, 0);
  g.block<K, K>(K * p.j, K * p.j) += b.block<K, K>(K, K);
}

MatrixXd stokesian_grand(int n, const FarFieldResistance& far, const NearPairs& near) {
  MatrixXd g = far.full();
  if (g.rows() != kGrand * n) throw std::invalid_argument("far-field resistance of another N");
  if (near.delta.size() != near.pairs.size())
    throw std::invalid_argument("stokesian_grand needs the near pairs' R2B − R2B∞ blocks");
  for (size_t k = 0; k < near.pairs.size(); ++k) add_pair_block(near.pairs[k], near.delta[k], g);
  return g;
}

VectorXd squirming_velocity(box::ConstRefX3 e, double B1, double B2) {
  const Eigen::Index n = e.rows();
  VectorXd v = VectorXd::Zero(kGrand * n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Vec3 ek = e.row(k).transpose();
    v.segment<3>(kGrand * k) = (2.0 / 3.0) * B1 * ek;
    v.segment<5>(kGrand * k + 6) = 0.6 * B2 * to_vec5(ek * ek.transpose() - Mat3::Identity() / 3.0);
  }
  return v;
}

namespace {
// Adds particle k's (F_sq, L_sq, S_sq) = (R_grand·V)_k to fl and stresslet.
void add_generalised(int k, const Eigen::Matrix<double, kGrand, 1>& g, Eigen::Ref<VectorXd> fl,
                     RowMatX5* stresslet) {
  fl.segment<6>(6 * k) += g.head<6>();
  if (stresslet) stresslet->row(k) += g.tail<5>().transpose();
}
}  // namespace

void add_squirming(const FarFieldResistance* far, const NearPairs& near,
                   const forcing::SquirmingModel& model, box::ConstRefX3 e, double B1, double B2,
                   Eigen::Ref<VectorXd> fl, RowMatX5* stresslet) {
  const int n = static_cast<int>(e.rows());
  const bool pairs = model.uses_pairs();
  if (pairs ? near.far.size() != near.pairs.size() : near.delta.size() != near.pairs.size())
    throw std::invalid_argument(pairs ? "squirming with the pair model needs the near pairs' R2B∞ blocks"
                                      : "squirming with the solitary model needs the near pairs' R2B − R2B∞");
  // The model: isolated V-response, plus Σ_near (F_sq,2B − isolated·V) if it uses pairs.
  model.add(e, near.pairs, B1, B2, fl, stresslet);
  const VectorXd v = squirming_velocity(e, B1, B2);
  if (far) {
    // (M∞)⁻¹·V minus the isolated part the model already counted.
    const VectorXd z = far->apply(v);
    const Mat11 iso = far_mobility_self().inverse();
    for (int k = 0; k < n; ++k)
      add_generalised(k, z.segment<kGrand>(kGrand * k) - iso * v.segment<kGrand>(kGrand * k), fl,
                      stresslet);
  }
  // Near pairs: with the pair model its exact pair result replaces R2B∞·V (add −(R2B∞ −
  // isolated)·V); with the solitary model the squirmer is the rigid sphere with intrinsic
  // velocity V at every distance (add (R2B − R2B∞)·V), so F_sq = R_grand·V.
  for (size_t k = 0; k < near.pairs.size(); ++k) {
    const auto& p = near.pairs[k];
    Eigen::Matrix<double, 2 * kGrand, 1> vp;
    vp << v.segment<kGrand>(kGrand * p.i), v.segment<kGrand>(kGrand * p.j);
    const Eigen::Matrix<double, 2 * kGrand, 1> w = pairs ? Eigen::Matrix<double, 2 * kGrand, 1>(-(near.far[k] * vp))
                                                         : Eigen::Matrix<double, 2 * kGrand, 1>(near.delta[k] * vp);
    add_generalised(p.i, w.head<kGrand>(), fl, stresslet);
    add_generalised(p.j, w.tail<kGrand>(), fl, stresslet);
  }
}

}  // namespace squirmers::hydrodynamics
