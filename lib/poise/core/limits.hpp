#pragma once
// Documented limits on every input dimension, checked before any heavy work (README "Limits").
// One place, so that readers, builders, engines and the CLI agree and the README can list them.

#include <cstddef>

namespace poise::limits {

/// Contacts of one scene (given plus derived from terrain + feet).
inline constexpr std::size_t max_contacts = 4096;

}  // namespace poise::limits
