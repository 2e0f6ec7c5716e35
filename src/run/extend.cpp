// run/extend.cpp — which keys may change on an extending --resume, and reopening finished
// replicas (see extend.hpp).
#include "run/extend.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "io/protocol.hpp"
#include "run/replica.hpp"

namespace grangas {

namespace {

// "table.key" of the first line where two to_toml texts differ.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  std::string la, lb, table;
  while (std::getline(ia, la) && std::getline(ib, lb)) {
    if (la.rfind('[', 0) == 0) table = la.substr(1, la.find(']') - 1);
    if (la != lb) {
      const std::string& l = la.find('=') != std::string::npos ? la : lb;
      return table + "." + l.substr(0, l.find_first_of(" ="));
    }
  }
  return "the configuration";
}

}  // namespace

Config extended_config(const std::filesystem::path& dir,
                       const std::vector<std::string>& overrides) {
  std::ifstream in(dir / "config.toml", std::ios::binary);
  if (!in)
    throw InputError(fmt::format("--resume '{}' holds no run (no config.toml)", dir.string()));
  std::ostringstream text;
  text << in.rdbuf();
  const Config old = parse_config(text.str());
  const Config next = parse_config(text.str(), overrides);
  if (protocol_of(old) == Protocol::Cooling)
    throw InputError(
        "run.protocol = \"cooling\" runs cannot be extended with --resume --set "
        "(increase run.cooling_collisions in a new run from its final.h5)");
  if (next.run.data_sets < old.run.data_sets)
    throw InputError(
        fmt::format("run.data_sets = {} is below the {} this run already asked for "
                    "(--resume can only add data sets)",
                    next.run.data_sets, old.run.data_sets));
  Config same = next;
  same.run.data_sets = old.run.data_sets;
  same.output.checkpoint_seconds = old.output.checkpoint_seconds;
  same.output.progress_seconds = old.output.progress_seconds;
  if (!(same == old)) {
    throw InputError(fmt::format(
        "{} cannot be changed on --resume (it would change what was already measured); only "
        "run.data_sets, output.checkpoint_seconds and output.progress_seconds may",
        first_difference(to_toml(old), to_toml(same))));
  }
  return next;
}

void extend_replica_state(ReplicaState& st, const Config& config) {
  const uint32_t want = replica_data_sets(uint32_t(config.run.data_sets), st.replica, st.replicas);
  if (want == st.data_sets) return;
  if (want < st.sets.size())
    throw InputError(
        fmt::format("replica {} already measured {} data sets, more than the {} of "
                    "run.data_sets = {}",
                    st.replica, st.sets.size(), want, config.run.data_sets));
  if (st.phase == ReplicaPhase::Done && st.exit_code != 0)
    throw InputError(fmt::format("replica {} ended with an error ({}); it cannot be extended",
                                 st.replica, st.failure));
  st.data_sets = want;
  st.config_toml = to_toml(config);
  if (st.phase == ReplicaPhase::Done && st.sets.size() < want) st.phase = ReplicaPhase::Measuring;
}

}  // namespace grangas
