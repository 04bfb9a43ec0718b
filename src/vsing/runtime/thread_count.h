// The worker thread count a user asks for, bounded by the machine: more threads than cores only costs
// memory (one chunk buffer each), and oneTBB cannot create an arena of tens of thousands of threads.
#pragma once

#include <iosfwd>

namespace vsing {

/// The machine's hardware threads (at least 1).
int hardware_threads();

/// `requested` bounded to hardware_threads(); 0 or less means "all cores" and gives 0. When a
/// request is lowered and `note` is given, one line says so ("vsing: --threads 65537 is more than this
/// machine's 2 hardware threads: using 2").
int clamp_threads(long requested, std::ostream* note = nullptr);

}  // namespace vsing
