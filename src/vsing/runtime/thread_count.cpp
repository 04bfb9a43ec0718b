// Thread counts bounded by the machine.
#include "vsing/runtime/thread_count.h"

#include <ostream>
#include <thread>

namespace vsing {

int hardware_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

int clamp_threads(long requested, std::ostream* note) {
  if (requested <= 0) return 0;
  const int hw = hardware_threads();
  if (requested <= hw) return static_cast<int>(requested);
  if (note)
    *note << "vsing: --threads " << requested << " is more than this machine's " << hw << " hardware threads: using "
          << hw << "\n";
  return hw;
}

}  // namespace vsing
