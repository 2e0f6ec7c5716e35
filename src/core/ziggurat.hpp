// core/ziggurat.hpp — standard normal variates by the ziggurat method, fed by a RandomStream.
//
// Marsaglia & Tsang's ziggurat (J. Stat. Softw. 5(8), 2000) in Doornik's form (Doornik 2005,
// "An improved ziggurat method"): 128 layers of equal area V, one 64-bit word per try whose low
// 7 bits choose the layer and whose high 53 bits give the abscissa, so the two never share bits
// (Marsaglia–Tsang's 32-bit version takes both from one word, which correlates the layer with
// the value's low bits: Leong, Zhang, Lee, Luk & Villasenor, J. Stat. Softw. 12(7), 2005).
// The wedges and the tail beyond R (Marsaglia 1964) are exact rejection samples, so the
// variates are exactly N(0,1) up to the 53-bit resolution; ~99 % of draws cost one word pair
// and a multiply. The tables are built once with std::exp / std::log (no compile-time table
// to drift from the code that derives it).
#pragma once
#include <cmath>
#include <cstdint>

#include "core/random.hpp"

namespace grangas {

class Ziggurat {
 public:
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;       // start of the tail (Doornik, Table 1)
  static constexpr double kV = 9.91256303526217e-3;  // area of every layer

  Ziggurat() {
    double f = std::exp(-0.5 * kR * kR);
    x_[0] = kV / f;  // the base "rectangle" extended so that its area is V (it holds the tail)
    x_[1] = kR;
    x_[kLayers] = 0;
    for (int i = 2; i < kLayers; ++i) {
      x_[i] = std::sqrt(-2.0 * std::log(kV / x_[i - 1] + f));
      f = std::exp(-0.5 * x_[i] * x_[i]);
    }
    for (int i = 0; i < kLayers; ++i) ratio_[i] = x_[i + 1] / x_[i];
  }

  // One standard normal; consumes two words of `rng` per try (the first is the high half).
  double operator()(RandomStream& rng) const {
    for (;;) {
      const uint64_t w = next_u64(rng);
      const int i = int(w & 0x7F);                     // layer: the low 7 bits
      const double u = 2.0 * uniform53(w) - 1.0;       // abscissa in (-1, 1): the high 53 bits
      if (std::fabs(u) < ratio_[i]) return u * x_[i];  // inside the rectangle: ~99 %
      if (i == 0) {                                    // the tail beyond R (Marsaglia 1964), exact
        double t, y;
        do {
          t = std::log(uniform53(next_u64(rng))) / kR;
          y = std::log(uniform53(next_u64(rng)));
        } while (-2.0 * y < t * t);
        return u < 0 ? t - kR : kR - t;
      }
      // The wedge between the rectangle of layer i and the curve exp(-x^2/2).
      const double xx = u * x_[i];
      const double f0 = std::exp(-0.5 * (x_[i] * x_[i] - xx * xx));
      const double f1 = std::exp(-0.5 * (x_[i + 1] * x_[i + 1] - xx * xx));
      if (f1 + uniform53(next_u64(rng)) * (f0 - f1) < 1.0) return xx;
    }
  }

  // The one shared table set (a function-local static: built on first use, thread-safe).
  static const Ziggurat& standard() {
    static const Ziggurat z;
    return z;
  }

 private:
  static uint64_t next_u64(RandomStream& rng) {
    const uint64_t hi = rng.next_u32();
    return hi << 32 | rng.next_u32();
  }
  // Uniform in (0, 1) from the high 53 bits, never 0 or 1.
  static double uniform53(uint64_t w) {
    return (double(w >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }
  double x_[kLayers + 1];
  double ratio_[kLayers];  // x[i+1] / x[i]: below it a draw is inside layer i's rectangle
};

// A standard normal from the shared tables.
inline double normal_ziggurat(RandomStream& rng) {
  return Ziggurat::standard()(rng);
}

}  // namespace grangas
