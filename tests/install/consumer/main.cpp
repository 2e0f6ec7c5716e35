// consumer/main.cpp — uses the installed API: the Enskog collision frequency (paper Eq. 9's
// omega_E) and a small elastic Engine whose measured collision rate must match it; with
// arguments RUN_DIR OUT_DIR, also analyze_run (run/analyze.hpp) on a run with snapshots.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "grangas/grangas.hpp"

int main(int argc, char** argv) {
  using namespace grangas;
  if (argc == 3) {
    AnalyzeOptions o;
    o.out_dir = argv[2];
    o.overrides = {"measure.speed_bin=0.2"};
    o.quiet = true;
    const AnalyzeResult r = analyze_run(argv[1], o);
    std::printf("analyze_run: %zu frames into %s\n", r.frames, r.out_dir.c_str());
    if (r.frames == 0 || !std::filesystem::exists(r.out_dir / "summary.json")) return 1;
  }
  const uint32_t n = 256;
  const double nu = 0.2, temp = 1.0, t_end = 10.0;
  EngineParams p;
  p.box_length = std::cbrt(n * M_PI / 6 / nu);
  Engine eng(p, lattice_positions(n, p.box_length), maxwellian_velocities(n, temp, 7));
  eng.advance_to(t_end);
  const double mom = norm(eng.momentum());
  const double rate = 2.0 * double(eng.stats().collisions) / (n * eng.time());
  const double omega = theory::collision_frequency(nu, temp);
  std::printf("collision rate %.4f, Enskog %.4f, |P| = %.2e\n", rate, omega, mom);
  // ~6000 collisions: Poisson error ~1.3 %, the Carnahan-Starling chi ~1 % at nu = 0.2 and the
  // lattice start's relaxation (~1 collision time of 48) a few %: 10 % fails only if the API is
  // broken (a factor of 2 or sqrt(pi) lost), not by chance.
  const bool ok = std::abs(rate / omega - 1.0) < 0.10 && mom < 1e-12;
  return ok ? 0 : 1;
}
