// Private to the engine: the checksum written beside every binary file it
// reads back (model.bin, checkpoint-N.bin, checkpoint-N-plan.bin) and the
// hex form the JSON files hold it in.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace rbfnav {

/// 64-bit FNV-1a of the bytes: catches a truncated, extended or damaged
/// file (not an adversary).
inline std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

/// v as 16 lowercase hex digits.
inline std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace rbfnav
