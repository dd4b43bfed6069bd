#include "squirmers/io/run_file.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "squirmers/core/errors.hpp"

namespace squirmers::io {

namespace {
constexpr std::int64_t kFormatVersion = 2;

// Time-dependent elements (H5MD: value/step/time) a run file may hold.
const std::array<const char*, 10> kElements = {
    "particles/all/position",       "particles/all/image",         "particles/all/orientation",
    "particles/all/box/edges",      "observables/min_gap",         "observables/lees_edwards_offset",
    "observables/polar_order",      "observables/stress_pieces",   "observables/velocity",
    "observables/angular_velocity"};

std::optional<double> optional_attr(hid_t g, const char* name) {
  if (!has_attr(g, name)) return std::nullopt;
  return read_attr_double(g, name);
}

core::RowMatX3 read_x3(hid_t loc, const std::string& path) {
  Handle d = open_dataset(loc, path);
  const auto dims = shape(d);
  if (dims.size() != 2 || dims[1] != 3) throw std::runtime_error(path + " must have shape (n, 3)");
  const auto v = read_doubles(d);
  return Eigen::Map<const core::RowMatX3>(v.data(), static_cast<Eigen::Index>(dims[0]), 3);
}

void append_element(hid_t file, const std::string& path, hid_t memtype, const void* value,
                    long step, double t) {
  Handle v = open_dataset(file, path + "/value");
  append_row(v, memtype, value);
  Handle s = open_dataset(file, path + "/step");
  const std::int64_t st = step;
  append_row(s, H5T_NATIVE_INT64, &st);
  Handle tm = open_dataset(file, path + "/time");
  append_row(tm, H5T_NATIVE_DOUBLE, &t);
}
}  // namespace

RunFile::RunFile(const std::string& path) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by exceptions
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw std::runtime_error(path + ": not a readable HDF5 file (missing, unreadable or corrupt)");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0)
    throw std::runtime_error(path + ": cannot be opened for writing (permissions, or corrupt): " +
                             error_detail());
  file_ = Handle(f, "opening " + path);
  if (!has_attr(file_, "squirmers_run_file"))
    throw std::runtime_error(path + ": not a squirmers run file (no squirmers_run_file attribute)");
  const auto version = read_attr_int(file_, "squirmers_run_file");
  if (version != kFormatVersion)
    throw std::runtime_error(core::concat(path, ": run file format ", version, ", this build reads ",
                                          kFormatVersion));
  for (const char* g : {"parameters/scene", "parameters/run", "restart"})
    if (!exists(file_, g)) throw std::runtime_error(path + ": run file lacks /" + g);
  Handle scene = open_group(file_, "parameters/scene");
  n_ = read_attr_int(scene, "n");
}

dynamics::Scene RunFile::scene() const {
  Handle g = open_group(file_, "parameters/scene");
  dynamics::Scene s;
  s.n = static_cast<int>(read_attr_int(g, "n"));
  s.c = read_attr_double(g, "c");
  s.domain = core::parse<dynamics::DomainType>(read_attr_string(g, "domain"));
  // Absent in run files written before the flow key: simple shear.
  if (has_attr(g, "flow")) s.flow = core::parse<dynamics::FlowType>(read_attr_string(g, "flow"));
  s.Sq = read_attr_double(g, "Sq");
  s.beta = read_attr_double(g, "beta");
  s.squirming = core::parse<dynamics::SquirmingChoice>(read_attr_string(g, "squirming"));
  s.G_bh = optional_attr(g, "G_bh");
  s.G_bh_shear = optional_attr(g, "G_bh_shear");
  const auto gravity = read_attr_doubles(g, "gravity");
  if (gravity.size() != 3) throw std::runtime_error("scene gravity must be a 3-vector");
  s.gravity = core::Vec3(gravity[0], gravity[1], gravity[2]);
  s.J_sh = optional_attr(g, "J_sh");
  s.J_sq = optional_attr(g, "J_sq");
  s.alpha2 = read_attr_double(g, "alpha2");
  const auto seed = read_attr_int(g, "seed");
  if (seed < 0) throw std::runtime_error("scene seed must be >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  s.initial = core::parse<dynamics::InitialType>(read_attr_string(g, "initial"));
  s.initial_min_gap = read_attr_double(g, "initial_min_gap");
  if (exists(file_, "parameters/scene/positions")) s.positions = read_x3(file_, "parameters/scene/positions");
  if (exists(file_, "parameters/scene/orientations"))
    s.orientations = read_x3(file_, "parameters/scene/orientations");
  s.integrator = core::parse<dynamics::IntegratorType>(read_attr_string(g, "integrator"));
  s.dt = read_attr_double(g, "dt");
  s.tol = read_attr_double(g, "tol");
  s.cutoff = read_attr_double(g, "cutoff");
  s.solver = core::parse<hydrodynamics::SolverKind>(read_attr_string(g, "solver"));
  s.solver_tol = read_attr_double(g, "solver_tol");
  // Absent in run files written before the hydrodynamic models: the paper's pairwise model.
  if (has_attr(g, "hydrodynamics")) s.hydrodynamics = core::parse<hydrodynamics::ModelKind>(read_attr_string(g, "hydrodynamics"));
  if (has_attr(g, "r_lub")) s.r_lub = read_attr_double(g, "r_lub");
  if (has_attr(g, "ewald_tol")) s.ewald_tol = read_attr_double(g, "ewald_tol");
  return s;
}

run::Settings RunFile::settings() const {
  Handle g = open_group(file_, "parameters/run");
  run::Settings r;
  r.t_end = read_attr_double(g, "t_end");
  r.average_from = read_attr_double(g, "average_from");
  r.frame_interval = read_attr_double(g, "frame_interval");
  r.restart_every = static_cast<long>(read_attr_int(g, "restart_every"));
  r.stress = read_attr_int(g, "stress") != 0;
  return r;
}

std::string RunFile::database(const std::string& key) const {
  Handle g = open_group(file_, "parameters/database");
  return read_attr_string(g, key);
}

dynamics::PairTablePtr RunFile::pair_table() const {
  const std::string where = "parameters/pairdb";
  if (!exists(file_, where)) return nullptr;
  try {
    Handle g = open_group(file_, where);
    auto array = [&](const char* name, std::size_t size) {
      Handle d = open_dataset(file_, where + "/" + name);
      std::vector<double> v = read_doubles(d);
      if (size > 0 && v.size() != size)
        throw std::runtime_error(core::concat(where, "/", name, " must hold ", size, " values, has ",
                                              v.size()));
      return v;
    };
    auto values22 = [&](const char* name) {
      const std::vector<double> v = array(name, pairdb::kFunctions);
      pairdb::PairValues out;
      std::copy(v.begin(), v.end(), out.begin());
      return out;
    };
    std::vector<double> eps = array("eps", 0);
    auto table = std::make_shared<const pairdb::PairTable>(
        eps, array("values", eps.size() * pairdb::kFunctions),
        array("second", eps.size() * pairdb::kFunctions), values22("lubrication"),
        values22("tail_c"), values22("tail_c2"), values22("tail_p"), values22("limits"));
    const std::string recorded = read_attr_string(g, "sha256");
    const std::string actual = table->content_hash();
    if (recorded != actual)
      throw std::runtime_error("content hash " + actual + " differs from the recorded sha256 " +
                               recorded);
    return table;
  } catch (const std::exception& e) {
    throw std::runtime_error(path_ + ": the pair database in /" + where +
                             " is corrupt or was modified (" + e.what() + ")");
  }
}

long RunFile::frames() const {
  long m = -1;
  for (const char* e : kElements) {
    const std::string p = e;
    if (!exists(file_, p)) continue;
    for (const char* part : {"/value", "/step", "/time"}) {
      Handle d = open_dataset(file_, p + part);
      const long rows = static_cast<long>(shape(d).at(0));
      m = m < 0 ? rows : std::min(m, rows);
    }
  }
  return std::max(m, 0L);
}

std::optional<Restart> RunFile::restart() const {
  Handle r = open_group(file_, "restart");
  const auto current = read_attr_int(r, "current");
  if (current < 0) return std::nullopt;
  if (current > 1) throw std::runtime_error(path_ + ": /restart.current must be -1, 0 or 1");
  const std::string slot = core::concat("restart/slot", current);
  Handle g = open_group(file_, slot);
  Restart out;
  dynamics::Checkpoint& c = out.checkpoint;
  c.state.x = read_x3(file_, slot + "/x");
  c.state.e = read_x3(file_, slot + "/e");
  c.state.t = read_attr_double(g, "t");
  c.state.step = static_cast<long>(read_attr_int(g, "step"));
  c.min_gap_seen = read_attr_double(g, "min_gap_seen");
  // Files written before the rename call it lu_streak (the same count).
  c.factorisation_state = static_cast<long>(
      read_attr_int(g, H5Aexists(g, "factorisation_state") > 0 ? "factorisation_state" : "lu_streak"));
  out.frame = static_cast<long>(read_attr_int(g, "frame"));
  Handle sc = open_dataset(file_, slot + "/scalars");
  c.integrator.scalars = read_doubles(sc);
  Handle vec = open_dataset(file_, slot + "/vectors");
  const auto dims = shape(vec);
  const auto v = read_doubles(vec);
  const auto k = read_attr_int(g, "n_vectors");
  if (dims.size() != 2 || k < 0 || static_cast<hsize_t>(k) > dims[0])
    throw std::runtime_error(slot + ": n_vectors does not fit the vectors dataset");
  for (std::int64_t i = 0; i < k; ++i)
    c.integrator.vectors.emplace_back(
        Eigen::Map<const Eigen::VectorXd>(v.data() + i * dims[1], static_cast<Eigen::Index>(dims[1])));
  return out;
}

void RunFile::truncate(long frames) {
  for (const char* e : kElements) {
    const std::string p = e;
    if (!exists(file_, p)) continue;
    for (const char* part : {"/value", "/step", "/time"}) {
      Handle d = open_dataset(file_, p + part);
      set_rows(d, static_cast<hsize_t>(frames));
    }
  }
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

void RunFile::append(const run::Frame& f) {
  const auto have = [&](const char* p) { return exists(file_, p); };
  if (have("particles/all/position"))
    append_element(file_, "particles/all/position", H5T_NATIVE_DOUBLE, f.x.data(), f.step, f.t);
  if (have("particles/all/image"))
    append_element(file_, "particles/all/image", H5T_NATIVE_INT64, f.image.data(), f.step, f.t);
  if (have("particles/all/orientation"))
    append_element(file_, "particles/all/orientation", H5T_NATIVE_DOUBLE, f.e.data(), f.step, f.t);
  if (have("particles/all/box/edges")) {
    // Row-major 3 × 3, rows the box vectors.
    std::array<double, 9> m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[3 * i + j] = f.edges(i, j);
    append_element(file_, "particles/all/box/edges", H5T_NATIVE_DOUBLE, m.data(), f.step, f.t);
  }
  if (have("observables/min_gap"))
    append_element(file_, "observables/min_gap", H5T_NATIVE_DOUBLE, &f.min_gap, f.step, f.t);
  if (have("observables/lees_edwards_offset"))
    append_element(file_, "observables/lees_edwards_offset", H5T_NATIVE_DOUBLE, &f.offset, f.step, f.t);
  if (have("observables/polar_order")) {
    const std::array<double, 3> p = {f.polar_order.x(), f.polar_order.y(), f.polar_order.z()};
    append_element(file_, "observables/polar_order", H5T_NATIVE_DOUBLE, p.data(), f.step, f.t);
  }
  if (f.has_stress) {
    if (have("observables/stress_pieces"))
      append_element(file_, "observables/stress_pieces", H5T_NATIVE_DOUBLE, f.pieces.data(), f.step, f.t);
    const std::array<double, 3> u = {f.U.x(), f.U.y(), f.U.z()}, w = {f.W.x(), f.W.y(), f.W.z()};
    if (have("observables/velocity"))
      append_element(file_, "observables/velocity", H5T_NATIVE_DOUBLE, u.data(), f.step, f.t);
    if (have("observables/angular_velocity"))
      append_element(file_, "observables/angular_velocity", H5T_NATIVE_DOUBLE, w.data(), f.step, f.t);
  }
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error(path_ + ": flush failed");
}

void RunFile::write_restart(const dynamics::Checkpoint& c, long frame) {
  Handle r = open_group(file_, "restart");
  const auto current = read_attr_int(r, "current");
  const std::int64_t target = current == 0 ? 1 : 0;
  const std::string slot = core::concat("restart/slot", target);
  Handle g = open_group(file_, slot);
  {
    Handle x = open_dataset(file_, slot + "/x");
    Handle e = open_dataset(file_, slot + "/e");
    if (shape(x) != std::vector<hsize_t>{hsize_t(n_), 3})
      throw std::runtime_error(slot + "/x does not have shape (n, 3)");
    write_doubles(x, c.state.x.data());
    write_doubles(e, c.state.e.data());
    Handle sc = open_dataset(file_, slot + "/scalars");
    if (shape(sc) != std::vector<hsize_t>{hsize_t(c.integrator.scalars.size())})
      throw std::runtime_error(slot + "/scalars has the wrong length for this integrator");
    write_doubles(sc, c.integrator.scalars.data());
    Handle vec = open_dataset(file_, slot + "/vectors");
    const auto dims = shape(vec);
    if (dims.size() != 2 || dims[0] < c.integrator.vectors.size() || dims[1] != hsize_t(6 * n_))
      throw std::runtime_error(slot + "/vectors is too small for the integrator's memory");
    std::vector<double> v(dims[0] * dims[1], 0.0);
    for (size_t i = 0; i < c.integrator.vectors.size(); ++i)
      std::copy(c.integrator.vectors[i].data(), c.integrator.vectors[i].data() + dims[1],
                v.begin() + static_cast<std::ptrdiff_t>(i * dims[1]));
    write_doubles(vec, v.data());
  }
  write_attr_double(g, "t", c.state.t);
  write_attr_int(g, "step", c.state.step);
  write_attr_double(g, "min_gap_seen", c.min_gap_seen);
  write_attr_int(g, "factorisation_state", c.factorisation_state);
  write_attr_int(g, "n_vectors", static_cast<std::int64_t>(c.integrator.vectors.size()));
  write_attr_int(g, "frame", frame);
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error(path_ + ": flush failed");
  write_attr_int(r, "current", target);
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error(path_ + ": flush failed");
}

void RunFile::write_dt(double dt) {
  Handle g = open_group(file_, "parameters/scene");
  write_attr_double(g, "dt", dt);
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error(path_ + ": flush failed");
}

}  // namespace squirmers::io
