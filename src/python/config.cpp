// python/config.cpp — the configuration reader of the CLI for Python: TOML text or a file plus
// `table.key=value` overrides (what `--set` takes) through the same parse_config, so every
// check and every error message is the CLI's. grangas.Config keeps the resolved TOML text.
#include "io/config.hpp"

#include <pybind11/stl.h>

#include "io/config_json.hpp"
#include "python/bindings.hpp"

namespace grangas::python {

void bind_config(py::module_& m) {
  m.def(
      "resolve_config",
      [](const std::string& toml_text, const std::vector<std::string>& overrides) {
        return to_toml(parse_config(toml_text, overrides));
      },
      py::arg("toml_text"), py::arg("overrides") = std::vector<std::string>{},
      "parse_config(text, overrides) as resolved TOML; InputError with the CLI's message");
  m.def(
      "resolve_config_file",
      [](const std::string& path, const std::vector<std::string>& overrides) {
        return to_toml(load_config_file(path, overrides));
      },
      py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
      "load_config_file(path, overrides) as resolved TOML");
  m.def(
      "config_json",
      [](const std::string& toml_text) { return config_json(parse_config(toml_text)).dump(); },
      py::arg("toml_text"), "the resolved configuration as JSON text (as in summary.json)");
}

}  // namespace grangas::python
