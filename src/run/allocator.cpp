// run/allocator.cpp — see allocator.hpp.
#include "run/allocator.hpp"

// A standard header first: __GLIBC__ is defined by <features.h>, which every libc header
// includes; tested before any, it is undefined and the setting compiles to nothing.
#include <cstdlib>
#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace grangas {

void use_run_allocator_settings() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
}

}  // namespace grangas
