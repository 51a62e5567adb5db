// The bodies of the fuzz targets (docs/robustness.md), shared by the libFuzzer
// mains (fuzz_*_main.cpp, built with -DRAILCAR_FUZZ=ON and clang) and by the
// regression test that replays every kept input in the normal build. Each takes
// arbitrary bytes and must return without crashing, whatever they are: errors
// are diagnostics or exceptions of the documented types, never a signal.
#pragma once

#include <cstddef>
#include <cstdint>

namespace railcar::fuzz {

/// The bytes as an assembly file (written to a temporary file: the loader reads
/// files, and `extends`/truck paths are relative to one); loaded, and assembled
/// if it loads.
void assembly_text(const std::uint8_t* data, std::size_t size);

/// The bytes as a measured-track CSV (plugins/measured): read, and sampled at
/// a few distances if it reads.
void measured_csv(const std::uint8_t* data, std::size_t size);

/// The bytes as command-line overrides of a valid car file, one per line:
/// `--track-param key=value` (LoadOptions::track_params) with --track harmonic.
/// (The --set overrides of the command-line branch, LoadOptions::sets, take the
/// same path once they exist: add them here.)
void track_params(const std::uint8_t* data, std::size_t size);
/// `--set dotted.path=value` lines (LoadOptions::sets) on the same small car.
void set_overrides(const std::uint8_t* data, std::size_t size);

}  // namespace railcar::fuzz
