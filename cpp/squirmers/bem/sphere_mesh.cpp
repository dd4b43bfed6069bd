#include "squirmers/bem/sphere_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "squirmers/core/errors.hpp"

namespace squirmers::bem {
namespace {

using core::Vec3;

// The 12 icosahedron vertices (unit) and its 20 faces (vertex triples at edge distance).
void icosahedron(std::vector<Vec3>& v, std::vector<std::array<int, 3>>& f) {
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  v.clear();
  for (int s1 : {-1, 1})
    for (int s2 : {-1, 1}) {
      v.emplace_back(0.0, s1, s2 * phi);
      v.emplace_back(s1, s2 * phi, 0.0);
      v.emplace_back(s2 * phi, 0.0, s1);
    }
  for (auto& x : v) x.normalize();
  // Put vertex 0 at +z: rotate with the frame (t1, t2, v0).
  const Vec3 z = v[0];
  Vec3 t1 = (std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(z).normalized();
  const Vec3 t2 = z.cross(t1);
  for (auto& x : v) x = Vec3(x.dot(t1), x.dot(t2), x.dot(z));
  double emin = 1e9;
  for (size_t i = 1; i < v.size(); ++i) emin = std::min(emin, (v[i] - v[0]).norm());
  auto adj = [&](int a, int b) { return std::abs((v[a] - v[b]).norm() - emin) < 1e-9; };
  f.clear();
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b)
      for (int c = b + 1; c < 12; ++c)
        if (adj(a, b) && adj(b, c) && adj(a, c)) f.push_back({a, b, c});
  if (f.size() != 20) throw std::logic_error("icosahedron: expected 20 faces");
}

// Polar-angle map θ → θ' of the grading (sphere_mesh.hpp). θ(θ') = C ∫₀^θ' dt/σ(t), with C
// fixed by θ(π) = π, tabulated and inverted by cubic Hermite interpolation.
class GradingMap {
 public:
  explicit GradingMap(const Grading& g) : g_(g) {
    const int m = 4096;
    const double pi = std::acos(-1.0);
    tp_.resize(m + 1);
    th_.resize(m + 1);
    double acc = 0.0;
    tp_[0] = 0.0;
    th_[0] = 0.0;
    for (int k = 1; k <= m; ++k) {
      const double a = pi * (k - 1) / m, b = pi * k / m;
      // Simpson on each cell: integrand smooth on the scale δ ≫ π/m for δ ≥ 1e-3·... (δ is
      // ≥ 0.05 in practice, cells are 7.7e-4 wide).
      acc += (b - a) / 6.0 * (inv_sigma(a) + 4.0 * inv_sigma(0.5 * (a + b)) + inv_sigma(b));
      tp_[k] = b;
      th_[k] = acc;
    }
    c_ = pi / acc;
    for (auto& t : th_) t *= c_;
  }
  // θ' for a given θ ∈ [0, π].
  double operator()(double theta) const {
    auto it = std::upper_bound(th_.begin(), th_.end(), theta);
    size_t k = std::min<size_t>(std::max<ptrdiff_t>(it - th_.begin(), 1), th_.size() - 1);
    const double t0 = th_[k - 1], t1 = th_[k], p0 = tp_[k - 1], p1 = tp_[k];
    const double h = t1 - t0, s = (theta - t0) / h;
    // dθ'/dθ = σ(θ')/C at both ends.
    const double d0 = sigma(p0) / c_ * h, d1 = sigma(p1) / c_ * h;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    return h00 * p0 + h10 * d0 + h01 * p1 + h11 * d1;
  }

 private:
  double sigma(double t) const {
    const double c2 = 4.0 * std::sin(0.5 * t) * std::sin(0.5 * t);
    return std::sqrt((g_.delta * g_.delta + c2) / (g_.width * g_.width + c2));
  }
  double inv_sigma(double t) const { return 1.0 / sigma(t); }
  Grading g_;
  double c_ = 1.0;
  std::vector<double> tp_, th_;
};

double chord_size(const SphereMesh& m, const std::array<int, 6>& e) {
  const Vec3 a = m.nodes.row(e[0]), b = m.nodes.row(e[1]), c = m.nodes.row(e[2]);
  return std::max({(a - b).norm(), (b - c).norm(), (c - a).norm()});
}

}  // namespace

double SphereMesh::pole_element_size() const {
  const Vec3 p = centre + pole;
  double best = 1e300, size = 0.0;
  for (const auto& e : elements) {
    const Vec3 c = (Vec3(nodes.row(e[0])) + Vec3(nodes.row(e[1])) + Vec3(nodes.row(e[2]))) / 3.0;
    const double dist = (c - p).norm();
    if (dist < best - 1e-12) best = dist, size = chord_size(*this, e);
    else if (dist < best + 1e-12) size = std::max(size, chord_size(*this, e));
  }
  return size;
}

double SphereMesh::max_element_size() const {
  double s = 0.0;
  for (const auto& e : elements) s = std::max(s, chord_size(*this, e));
  return s;
}

SphereMesh make_sphere_mesh(int level, const core::Vec3& centre, const core::Vec3& pole,
                            const Grading& grading) {
  core::require_in("level", level, 1, 64);
  core::require_in("grading.delta", grading.delta, 0.0, 10.0);
  core::require_greater("grading.width", grading.width, 0.0);
  if (!(pole.norm() > 0.0)) throw std::invalid_argument("pole must be a non-zero vector");

  std::vector<Vec3> iv;
  std::vector<std::array<int, 3>> faces;
  icosahedron(iv, faces);

  // Nodes: points of the frequency-2n geodesic grid, deduplicated across faces by their
  // rounded coordinates; vertex (a, b) of the frequency-n grid is grid point (2a, 2b).
  const int n = level, m2 = 2 * level;
  std::map<std::array<long long, 3>, int> index;
  std::vector<Vec3> pts;
  auto node = [&](const std::array<int, 3>& f, int i, int j) {
    const int k = m2 - i - j;
    const Vec3 x = (double(i) * iv[f[0]] + double(j) * iv[f[1]] + double(k) * iv[f[2]]).normalized();
    const std::array<long long, 3> key{std::llround(x.x() * 1e9), std::llround(x.y() * 1e9),
                                       std::llround(x.z() * 1e9)};
    auto [it, fresh] = index.emplace(key, static_cast<int>(pts.size()));
    if (fresh) pts.push_back(x);
    return it->second;
  };

  SphereMesh mesh;
  mesh.level = level;
  mesh.grading = grading;
  mesh.centre = centre;
  mesh.pole = pole.normalized();
  for (const auto& f : faces) {
    auto tri = [&](int a0, int b0, int a1, int b1, int a2, int b2) {
      mesh.elements.push_back({node(f, 2 * a0, 2 * b0), node(f, 2 * a1, 2 * b1),
                               node(f, 2 * a2, 2 * b2), node(f, a0 + a1, b0 + b1),
                               node(f, a1 + a2, b1 + b2), node(f, a2 + a0, b2 + b0)});
    };
    for (int a = 0; a < n; ++a)
      for (int b = 0; a + b < n; ++b) {
        tri(a, b, a + 1, b, a, b + 1);
        if (a + b + 2 <= n) tri(a + 1, b, a + 1, b + 1, a, b + 1);
      }
  }
  if (static_cast<int>(pts.size()) != 40 * n * n + 2)
    throw std::logic_error("make_sphere_mesh: node deduplication failed");

  // Grading in the canonical frame (pole +z), then rotation taking +z to the pole.
  if (grading.delta > 0.0) {
    GradingMap g(grading);
    for (auto& x : pts) {
      const double theta = std::acos(std::clamp(x.z(), -1.0, 1.0));
      const double rho = std::hypot(x.x(), x.y());
      const double tp = g(theta);
      if (rho > 1e-14) x = Vec3(x.x() / rho * std::sin(tp), x.y() / rho * std::sin(tp), std::cos(tp));
    }
  }
  const Vec3 d = mesh.pole;
  const Vec3 t1 = (std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(d).normalized();
  const Vec3 t2 = d.cross(t1);
  mesh.nodes.resize(static_cast<Eigen::Index>(pts.size()), 3);
  for (size_t i = 0; i < pts.size(); ++i)
    mesh.nodes.row(static_cast<Eigen::Index>(i)) =
        (centre + pts[i].x() * t1 + pts[i].y() * t2 + pts[i].z() * d).transpose();
  return mesh;
}

SphereMesh mirror_mesh(const SphereMesh& mesh, const core::Vec3& d, const core::Vec3& plane_point) {
  const Vec3 u = d.normalized();
  SphereMesh out = mesh;
  auto reflect = [&](const Vec3& x) { return x - 2.0 * u.dot(x - plane_point) * u; };
  out.centre = reflect(mesh.centre);
  out.pole = mesh.pole - 2.0 * u.dot(mesh.pole) * u;
  for (Eigen::Index i = 0; i < mesh.nodes.rows(); ++i)
    out.nodes.row(i) = reflect(mesh.nodes.row(i).transpose()).transpose();
  return out;
}

}  // namespace squirmers::bem
