// run/allocator.cpp — see allocator.hpp.
#include "run/allocator.hpp"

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
