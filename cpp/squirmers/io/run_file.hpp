// Run files (docs/runfile.md) for the standalone executable: the same HDF5 layout the Python
// side writes (python/squirmers/runfile.py), read and extended with the HDF5 C library.
// The file is prepared by Python (scene, settings, empty datasets, two restart slots);
// this class reads the scene and the restart state, appends frames and writes restarts (the
// run::RunStore that run::drive writes to). The layout is run/run_layout.hpp's.
//
// Crash safety: each frame is appended to every element and flushed; then the restart state
// is written into the slot not in use, flushed, and only then /restart.current is switched
// to it and flushed. A kill at any moment leaves the previous restart slot intact; frames
// after it are cut off on resume and recomputed (bit for bit).
#pragma once

#include <optional>
#include <string>

#include "squirmers/dynamics/simulation.hpp"
#include "squirmers/io/hdf5_handle.hpp"
#include "squirmers/run/run_store.hpp"

namespace squirmers::io {

class RunFile : public run::RunStore {
 public:
  // Opens for reading and writing. Throws std::runtime_error naming the path when it is not
  // an HDF5 file or not a squirmers run file (format version 1).
  explicit RunFile(const std::string& path);

  dynamics::Scene scene() const;     // /parameters/scene (validated by the caller)
  run::Settings settings() const;    // /parameters/run
  std::string database(const std::string& key) const;  // /parameters/database attribute
  // The squirmer pair database the run file carries (/parameters/pairdb), null if it has
  // none. Throws std::runtime_error naming the file when the arrays are unreadable or their
  // content hash differs from the recorded sha256 (corrupt or modified).
  dynamics::PairTablePtr pair_table() const;
  long n() const { return n_; }
  long frames() const;               // complete frames (the shortest element)
  std::optional<run::Restart> restart() override;

  void truncate(long frames) override;
  void append(const run::Frame& f) override;
  void write_restart(const dynamics::Checkpoint& c, long frame) override;  // atomic (see above)
  void write_dt(double dt) override;

 private:
  std::string path_;
  Handle file_;
  long n_;
};

}  // namespace squirmers::io
