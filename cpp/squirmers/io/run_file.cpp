#include "squirmers/io/run_file.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "squirmers/core/errors.hpp"
#include "squirmers/run/run_layout.hpp"

namespace squirmers::io {

namespace {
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
  if (version != run::kRunFileFormat)
    throw std::runtime_error(core::concat(path, ": run file format ", version, ", this build reads ",
                                          run::kRunFileFormat));
  for (const char* g : {"parameters/scene", "parameters/run", "restart"})
    if (!exists(file_, g)) throw std::runtime_error(path + ": run file lacks /" + g);
  Handle scene = open_group(file_, "parameters/scene");
  n_ = read_attr_int(scene, "n");
}

dynamics::Scene RunFile::scene() const {
  const std::string where = "parameters/scene";
  Handle g = open_group(file_, where);
  // The attributes present, by the kind their field has (dynamics/scene_fields.hpp); the
  // explicit start's arrays are datasets.
  std::vector<std::pair<std::string, dynamics::FieldValue>> record;
  for (const dynamics::SceneField& f : dynamics::scene_fields()) {
    using K = dynamics::FieldKind;
    if (f.kind == K::Rows) {
      if (exists(file_, where + "/" + f.name)) record.emplace_back(f.name, read_x3(file_, where + "/" + f.name));
      continue;
    }
    if (!has_attr(g, f.name)) continue;
    switch (f.kind) {
      case K::Integer: record.emplace_back(f.name, read_attr_int(g, f.name)); break;
      case K::Number:
      case K::OptionalNumber: record.emplace_back(f.name, read_attr_double(g, f.name)); break;
      case K::Choice: record.emplace_back(f.name, read_attr_string(g, f.name)); break;
      case K::Vector3: {
        const auto v = read_attr_doubles(g, f.name);
        if (v.size() != 3) throw std::runtime_error(core::concat(path_, ": scene ", f.name, " must be a 3-vector"));
        record.emplace_back(f.name, core::Vec3(v[0], v[1], v[2]));
        break;
      }
      case K::Rows: break;
    }
  }
  return run::scene_from_record(record);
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
  for (const run::Element& e : run::run_elements()) {
    const std::string p = e.path;
    if (!exists(file_, p)) continue;
    for (const char* part : {"/value", "/step", "/time"}) {
      Handle d = open_dataset(file_, p + part);
      const long rows = static_cast<long>(shape(d).at(0));
      m = m < 0 ? rows : std::min(m, rows);
    }
  }
  return std::max(m, 0L);
}

std::optional<run::Restart> RunFile::restart() {
  Handle r = open_group(file_, "restart");
  const auto current = read_attr_int(r, "current");
  if (current < 0) return std::nullopt;
  if (current > 1) throw std::runtime_error(path_ + ": /restart.current must be -1, 0 or 1");
  const std::string slot = core::concat("restart/slot", current);
  Handle g = open_group(file_, slot);
  run::Restart out;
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
  for (const run::Element& e : run::run_elements()) {
    const std::string p = e.path;
    if (!exists(file_, p)) continue;
    for (const char* part : {"/value", "/step", "/time"}) {
      Handle d = open_dataset(file_, p + part);
      set_rows(d, static_cast<hsize_t>(frames));
    }
  }
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

void RunFile::append(const run::Frame& f) {
  for (const run::Element& e : run::run_elements()) {
    if (e.stress_only && !f.has_stress) continue;
    if (!exists(file_, e.path)) continue;
    const std::vector<double> value = run::frame_value(f, e);
    if (e.integer) {
      const std::vector<std::int64_t> counts(value.begin(), value.end());
      append_element(file_, e.path, H5T_NATIVE_INT64, counts.data(), f.step, f.t);
    } else {
      append_element(file_, e.path, H5T_NATIVE_DOUBLE, value.data(), f.step, f.t);
    }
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
