// engine/kick_ahead.hpp — (private) the next global kick's pairing and xi, drawn by a
// background thread while the event loop runs (kicks.cpp). The draws are counter-based
// functions of (seed, step), so they are the numbers drawn in place. On the heap, owned by
// the Engine: the job holds this block's address, not the engine's, so an engine may move.
#pragma once
#include <cstdint>
#include <vector>

#include "core/background_task.hpp"
#include "core/vec3.hpp"
#include "engine/engine.hpp"
#include "forcing/white_noise.hpp"

namespace grangas {

struct Engine::KickAhead {
  explicit KickAhead(const WhiteNoise& w) : noise(w) {}
  WhiteNoise noise;              // a copy: its own scratch, and the strength it was drawn with
  uint64_t step = ~uint64_t(0);  // the kick step whose draws are complete in slots, xi
  std::vector<uint32_t> slots;
  std::vector<Vec3> xi;
  BackgroundTask task;  // last: destroyed (joined) first
};

}  // namespace grangas
