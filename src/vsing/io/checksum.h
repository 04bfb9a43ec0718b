// FNV-1a 64: the checksum recorded beside every chunk and block file vsing writes, so that a flipped byte
// in a shard is found when it is merged or resumed (not a cryptographic hash: damage, not tampering).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace vsing {

/// FNV-1a 64 of `bytes` (offset basis 0xcbf29ce484222325, prime 0x100000001b3), continued from `h`.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL);

/// 16 lower-case hex digits.
std::string hex64(std::uint64_t v);

}  // namespace vsing
