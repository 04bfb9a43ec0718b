// How much memory a request may take before any of it is allocated: the machine's physical memory, or
// less by $VSING_MEMORY_LIMIT. A request beyond it is refused with the estimate and the largest value
// that fits, instead of failing in the allocator (or in the kernel's OOM killer) half-way.
#pragma once

#include <string>

namespace vsing {

/// "12.3 MB", "4.0 TB", "512 B": a size for messages (powers of 1000).
std::string human_bytes(double bytes);

/// The limit check_memory() applies, in bytes: physical memory, lowered by $VSING_MEMORY_LIMIT
/// ("2G", "500M", "64k" or a plain number of bytes). A malformed value is an InputError naming it.
double memory_limit();

/// Refuses a request whose estimated memory `bytes` exceeds memory_limit(): throws
/// InputError(where, 0, field, ...) with the estimate, `what` (e.g. "3.6e9 grid nodes") and `expected`
/// (e.g. "--cells <= 1200").
void check_memory(const std::string& where, const std::string& field, double bytes, const std::string& what,
                  const std::string& expected);

}  // namespace vsing
