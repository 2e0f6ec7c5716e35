// python/sweep.cpp — the sweep table's flattening of a summary (sweep/sweep_table.hpp), so
// Python tables of runs have sweep.csv's columns without a second implementation.
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include "python/bindings.hpp"
#include "sweep/sweep_table.hpp"

namespace grangas::python {

void bind_sweep(py::module_& m) {
  m.def(
      "summary_numbers",
      [](const std::string& json_text) {
        return summary_numbers(nlohmann::json::parse(json_text));
      },
      py::arg("summary_json"),
      "{dotted name: number} of a summary.json text, as the sweep table flattens it (booleans "
      "0/1, wall-clock fields left out; docs/sweep.md)");
}

}  // namespace grangas::python
