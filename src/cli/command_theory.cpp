// cli/command_theory.cpp — `grangas theory`: kinetic-theory predictions for one state point.
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "core/errors.hpp"
#include "theory/mixture_report.hpp"
#include "theory/report.hpp"

namespace grangas::cli {

namespace {

struct TheoryArgs {
  double restitution = 0;
  double volume_fraction = 0;
  std::optional<double> temperature;
  std::optional<double> strength;
  bool json = false;
  std::vector<std::string> species;  // "DIAMETER:MASS:FRACTION" each
  std::vector<std::string> pairs;    // "S:T:E" each (species indices from 0)
};

// A list of numbers separated by ':' (n of them), or InputError naming the option.
std::vector<double> numbers(const std::string& text, size_t n, const char* option) {
  std::vector<double> out;
  size_t at = 0;
  while (out.size() < n) {
    const size_t end = text.find(':', at);
    try {
      size_t used = 0;
      const std::string item = text.substr(at, end == std::string::npos ? end : end - at);
      out.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      break;
    }
    if (end == std::string::npos) break;
    at = end + 1;
  }
  if (out.size() != n || std::count(text.begin(), text.end(), ':') != long(n - 1))
    throw InputError(fmt::format("{} '{}' must be {} numbers separated by ':'", option, text, n));
  return out;
}

// The mixture of --species / --pair, every pair at e unless a --pair names it.
theory::MixtureState mixture_of(const TheoryArgs& a) {
  theory::MixtureState m;
  m.volume_fraction = a.volume_fraction;
  for (const std::string& s : a.species) {
    const auto v = numbers(s, 3, "--species");
    m.species.push_back({v[0], v[1], v[2]});
  }
  const size_t k = m.species.size();
  m.restitution.assign(k * k, a.restitution);
  for (const std::string& p : a.pairs) {
    const auto v = numbers(p, 3, "--pair");
    const size_t s = size_t(v[0]), t = size_t(v[1]);
    if (!(v[0] >= 0 && v[1] >= 0 && double(s) == v[0] && double(t) == v[1] && s < k && t < k))
      throw InputError(
          fmt::format("--pair '{}': species indices must be integers in [0, {}]", p, k - 1));
    m.restitution[s * k + t] = m.restitution[t * k + s] = v[2];
  }
  return m;
}

int theory_command(const TheoryArgs& a) {
  if (!a.species.empty()) {
    const nlohmann::json r = theory::mixture_json(mixture_of(a), a.temperature, a.strength);
    fmt::print("{}", a.json ? r.dump(2) + "\n" : theory::mixture_text(r));
    return kExitOk;
  }
  if (!a.pairs.empty()) throw InputError("--pair needs --species");
  if (a.json) {
    fmt::print(
        "{}\n",
        theory::theory_json(a.restitution, a.volume_fraction, a.temperature, a.strength).dump(2));
  } else {
    fmt::print("{}",
               theory::theory_text(a.restitution, a.volume_fraction, a.temperature, a.strength));
  }
  return kExitOk;
}

}  // namespace

Command add_theory_command(CLI::App& parent) {
  auto args = std::make_shared<TheoryArgs>();
  CLI::App* app = parent.add_subcommand(
      "theory", "Print the Enskog and Sonine predictions (a2, chi, collision frequency, ...)");
  app->add_option("--restitution,-e", args->restitution, "Coefficient of restitution e in [0, 1]")
      ->required();
  app->add_option("--volume-fraction,-n", args->volume_fraction, "Volume fraction nu")->required();
  CLI::Option* t =
      app->add_option("--temperature,-T", args->temperature, "Granular temperature T (default 1)");
  CLI::Option* f = app->add_option("--strength,-F", args->strength,
                                   "White-noise strength F of Eq. 3 (sets T to its steady value)");
  t->excludes(f);
  app->add_flag("--json", args->json, "Print JSON instead of a table");
  app->add_option("--species", args->species,
                  "A mixture: one DIAMETER:MASS:FRACTION per species (repeat); prints the "
                  "temperature ratios of free cooling and of white-noise heating "
                  "(docs/mixtures.md)");
  app->add_option("--pair", args->pairs,
                  "With --species: S:T:E, the restitution of species pair (S, T) (repeat; "
                  "others use --restitution)");
  return {app, [args] { return theory_command(*args); }};
}

}  // namespace grangas::cli
