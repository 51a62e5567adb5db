// The key of the static-equilibrium cache (core/analysis/static_equilibrium.cpp):
// everything the rest depends on, as bytes, so that two solves whose keys are
// equal are the same computation and give the same bits. A wrong hit would be
// a wrong result, so the key is every field of the Model (each value's bits,
// names included, since the result carries them) and of the options, not a
// chosen few; tests/analysis (EquilibriumCache) fail when either struct gains a
// field, so that a new one is added here. Left out: Model::compiled_kernel (the
// solver detaches it: ForceEvaluation evaluates with the generic kernel).
#pragma once

#include <string>

#include "core/analysis/static_equilibrium.hpp"

namespace railcar {

std::string equilibrium_key(const Model& m, const EquilibriumOptions& o);

// The rests kept across processes (static_equilibrium's second cache,
// docs/robustness.md "Results kept across processes"): DIR/rest-HASH.bin in the user's
// private cache folder (core/util/private_cache.hpp, the compiled kernel's),
// holding its whole key (the code's identity, code_identity(): the build-ids
// of the executable and its libraries and the CPU features libm chooses by;
// then equilibrium_key) and the result's bytes. A file is used only if it is
// private to this user and holds this key byte for byte; RAILCAR_RESULT_CACHE=0
// turns the cache off (every process solves).

/// How many static_equilibrium calls this process answered from its cache in
/// memory (equilibrium_cache_hits, static_equilibrium.hpp) and from the cache folder (tests).
long equilibrium_file_hits();

/// Empties the cache in memory, so that the next call looks in the cache folder (tests).
void forget_equilibria_in_memory();

/// A result as bytes, every field (each double's bits), for the cache of rests
/// across processes (static_equilibrium.cpp); tests/analysis (EquilibriumCache)
/// fail when EquilibriumResult gains a field, so that a new one is added here.
std::string equilibrium_result_bytes(const EquilibriumResult& r);

/// The result `bytes` (equilibrium_result_bytes) hold from `at` to their end;
/// false if they are not one (too short, too long, a length beyond the end).
bool equilibrium_result_from_bytes(const std::string& bytes, size_t at, EquilibriumResult& r);

}  // namespace railcar
