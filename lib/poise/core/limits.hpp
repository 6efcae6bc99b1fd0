#pragma once
// Documented limits on every input dimension, checked before any heavy work (README "Limits").
// One place, so that readers, builders, engines and the CLI agree and the README can list them.

#include <cstddef>

namespace poise::limits {

/// Contacts of one scene (given plus derived from terrain + feet). The stability engine is O(k²) per CG
/// for frictional contacts (O(k³) when all are frictionless); at k = 1024 one verdict takes about a minute
/// on one core and a few megabytes (bench/stability/RESULTS.md).
inline constexpr std::size_t max_contacts = 1024;

}  // namespace poise::limits
