// measure/result_set.hpp — what a Sampler hands to the results.h5 writer: named axes, curves
// (every data set's values plus mean / std / count over data sets) and scalars, each with the
// quantity it is, its units and the paper's equation. Plain data: the writer (io/results_h5)
// needs to know nothing of the physics, and a later `grangas analyze` fills the same structure.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace grangas::measure {

struct Meta {
  std::string quantity;  // what it is, in words
  std::string units;     // e.g. "sigma", "T", "1" (dimensionless)
  std::string equation;  // where it is defined in Moon, Shattuck & Swift (2001)
};

struct ResultAxis {
  std::string group, name;  // dataset /group/name
  std::vector<double> values;
  Meta meta;
  bool integer = false;  // the values are integers (written as int64)
};

struct ResultCurve {
  std::string group, name;  // HDF5 group /group/name holding per_set, mean, std, count
  std::string axis;         // name of the axis dataset in the same group ("" for per-set scalars)
  Meta meta;
  std::vector<std::vector<double>> per_set;  // [data set][entry]
  std::vector<double> mean, std, count;
  bool integer = false;  // per_set holds integers (written as int64; mean and std stay doubles)
};

struct ResultScalar {
  std::string group, name;
  double value = 0;
  Meta meta;
};

struct ResultSet {
  std::vector<ResultAxis> axes;
  std::vector<ResultCurve> curves;
  std::vector<ResultScalar> scalars;
  nlohmann::json summary;  // the same fragment as Sampler::summary_json()
};

}  // namespace grangas::measure
