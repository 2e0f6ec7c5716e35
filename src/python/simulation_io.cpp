// python/simulation_io.cpp — the files of grangas.Simulation: its trajectory writers (the run's
// own H5MD, extended-XYZ and LAMMPS-dump writers, io/h5md.hpp and io/xyz_dump.hpp) and its
// checkpoint, a replica checkpoint of run/checkpoint.hpp (header, checksum, the engine's whole
// state) whose protocol state holds the Simulation's own bookkeeping as JSON.
#include <pybind11/stl.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "engine/engine.hpp"
#include "io/atomic_file.hpp"
#include "io/build_info.hpp"
#include "io/config.hpp"
#include "io/h5md.hpp"
#include "io/xyz_dump.hpp"
#include "python/bindings.hpp"
#include "run/checkpoint.hpp"
#include "run/equilibrate.hpp"
#include "run/plan.hpp"
#include "run/replica.hpp"

namespace grangas::python {

namespace {

namespace fs = std::filesystem;

fs::path part_of(fs::path p) {
  p += ".part";
  return p;
}

// One trajectory file written frame by frame as `path`.part and published to `path` by
// close() (a crash leaves only the .part, readable up to its last frame). A later append
// takes the published file back and continues it, so the file is complete after every
// Simulation.run() and grows over many.
class TrajectoryWriter {
 public:
  TrajectoryWriter(fs::path path, std::string format, double box_length, std::size_t n,
                   std::string config_toml)
      : path_(std::move(path)),
        format_(std::move(format)),
        box_(box_length),
        n_(n),
        toml_(std::move(config_toml)) {
    if (format_ != "h5md" && format_ != "extxyz" && format_ != "lammps")
      throw InputError("trajectory format '" + format_ +
                       "': must be \"h5md\", \"extxyz\" or \"lammps\"");
  }

  void append(const Engine& e, int64_t step) {
    const Snapshot snap = e.snapshot();
    if (format_ == "h5md") {
      if (!h5_)
        h5_ = std::make_unique<H5mdWriter>(
            frames_ == 0 ? H5mdWriter(path_, box_, n_, creator_version(), toml_)
                         : H5mdWriter::resume(path_, box_, n_, frames_));
      h5_->append(snap, step);
    } else {
      const fs::path part = part_of(path_);
      if (!open_) {
        if (frames_ == 0)
          write_extxyz(part, {}, false);  // empty (a stale .part of an earlier attempt goes)
        else if (!fs::exists(part))
          fs::rename(path_, part);
        open_ = true;
      }
      const std::span<const Snapshot> one(&snap, 1);
      if (format_ == "extxyz")
        write_extxyz(part, one, true);
      else
        write_lammps_dump(part, one, true, step);
    }
    ++frames_;
  }

  void close() {
    if (h5_) {
      h5_->close();
      h5_.reset();
    }
    if (open_) publish_file(part_of(path_), path_);
    open_ = false;
  }

  std::size_t frames() const { return frames_; }
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
  std::string format_;
  double box_;
  std::size_t n_;
  std::string toml_;
  std::unique_ptr<H5mdWriter> h5_;
  bool open_ = false;  // a text .part is being appended to
  std::size_t frames_ = 0;
};

// What Simulation.save() hands over besides the engine.
struct SavedSimulation {
  std::string config_toml, protocol_json;
  uint64_t seed = 0;
  uint32_t phase = 0;  // ReplicaPhase: equilibrating, measuring
  double t_start = 0;
  EngineStats start;
};

void save_simulation(const std::string& path, const SavedSimulation& s, const Engine& e,
                     const EquilibrationState& eq) {
  const Config c = parse_config(s.config_toml);
  ReplicaState st;
  st.config_toml = s.config_toml;
  st.replica = 0;
  st.replicas = uint32_t(c.run.replicas);
  st.seed = s.seed;
  st.data_sets = replica_data_sets(uint32_t(c.run.data_sets), 0, st.replicas);
  st.phase = ReplicaPhase(s.phase);
  st.eq = eq;
  st.t_start = s.t_start;
  st.start = s.start;
  st.time = e.time();
  st.kick_step = e.kick_step();
  st.strength = e.noise_strength();
  st.stats = e.stats();
  e.state_by_id(st.pos, st.vel);
  st.engine_state = e.save_state();
  st.protocol_state = s.protocol_json;
  write_file_atomic(path, encode_checkpoint(st));
}

// (config toml, seed, engine, equilibration state, phase, t_start, start counters, protocol)
py::tuple load_simulation(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("Simulation.load: '" + path + "' cannot be read");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  ReplicaState st = decode_checkpoint(bytes.str(), "'" + path + "'");  // InputError if damaged
  if (st.engine_state.empty())
    throw InputError("Simulation.load: '" + path + "' holds no engine state (a version-1 file)");
  const Config c = parse_config(st.config_toml);
  const EngineParams ep =
      replica_engine_params(make_plan(c), c, st.seed, unsigned(c.engine.threads));
  std::unique_ptr<Engine> e;
  try {
    e = std::make_unique<Engine>(ep, st.engine_state);
  } catch (const std::invalid_argument& err) {
    throw InputError("Simulation.load: '" + path + "': " + err.what());
  }
  e->restore_stats(st.stats);
  return py::make_tuple(st.config_toml, st.seed, py::cast(std::move(*e)), py::cast(st.eq),
                        uint32_t(st.phase), st.t_start, py::cast(st.start),
                        py::bytes(st.protocol_state));
}

}  // namespace

void bind_simulation_io(py::module_& m) {
  py::class_<TrajectoryWriter>(m, "TrajectoryWriter")
      .def(py::init([](const std::string& path, std::string format, double box, std::size_t n,
                       std::string toml) {
             return TrajectoryWriter(path, std::move(format), box, n, std::move(toml));
           }),
           py::arg("path"), py::arg("format"), py::arg("box_length"), py::arg("n_particles"),
           py::arg("config_toml") = std::string())
      .def("append", &TrajectoryWriter::append, py::arg("engine"), py::arg("step"),
           py::call_guard<py::gil_scoped_release>(), "one frame of the engine's state now")
      .def("close", &TrajectoryWriter::close, "publishes the file (idempotent)")
      .def_property_readonly("frames", &TrajectoryWriter::frames)
      .def_property_readonly("path", &TrajectoryWriter::path);
  py::class_<EquilibrationState>(m, "EquilibrationState");
  m.def(
      "publish_file",
      [](const std::string& tmp, const std::string& path) { publish_file(tmp, path); },
      py::arg("tmp"), py::arg("path"), "io/atomic_file's fsync and rename of a written file");
  m.def(
      "save_simulation",
      [](const std::string& path, const std::string& toml, uint64_t seed, const Engine& e,
         const EquilibrationState& eq, uint32_t phase, double t_start, const EngineStats& start,
         const py::bytes& protocol) {
        SavedSimulation s{toml, std::string(protocol), seed, phase, t_start, start};
        py::gil_scoped_release nogil;
        save_simulation(path, s, e, eq);
      },
      py::arg("path"), py::arg("config_toml"), py::arg("seed"), py::arg("engine"),
      py::arg("equilibration"), py::arg("phase"), py::arg("t_start"), py::arg("start"),
      py::arg("protocol_state"), "a replica checkpoint (run/checkpoint.hpp), written atomically");
  m.def("load_simulation", &load_simulation, py::arg("path"),
        "(config, seed, engine, equilibration state, phase, t_start, start, protocol state)");
}

}  // namespace grangas::python
