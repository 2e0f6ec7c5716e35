// grangas/grangas.hpp — the umbrella header of the public C++ API (docs/cpp_api.md): the
// kinetic theory, the event-driven engine and its initial state, the samplers, the run and DSMC
// drivers, the re-analysis of a run directory (run/analyze.hpp) and the config. Link
// grangas::grangas (find_package(grangas)).
#pragma once

#include "core/errors.hpp"
#include "core/exit_codes.hpp"
#include "core/random.hpp"
#include "core/snapshot.hpp"
#include "core/vec3.hpp"
#include "dsmc/run_dsmc.hpp"
#include "engine/engine.hpp"
#include "engine/initial_state.hpp"
#include "forcing/white_noise.hpp"
#include "io/config.hpp"
#include "measure/sampler.hpp"
#include "run/analyze.hpp"
#include "run/run.hpp"
#include "theory/enskog.hpp"
#include "theory/report.hpp"
#include "theory/sonine_theory.hpp"
