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

/// The bytes as an --out folder name and the state it finds (fuzz_app_entries.cpp):
/// byte 0 chooses what exists (a railcar output, a user's folder, a file, stale
/// staging folders of a dead process) and --force; the rest is the folder's
/// name in a scratch folder. StagedOutput must never remove or change a file it
/// did not write without --force, and never anything outside its folder.
void out_folder(const std::uint8_t* data, std::size_t size);

/// The bytes as plot's inputs (fuzz_app_entries.cpp): a CSV text, then after a
/// 0 byte --channels patterns one per line, as history.csv and as sweep.csv.
/// Every gnuplot script built must be whole commands with balanced quotes, and
/// every data line a row of numbers or NaN of the plot's width.
void plot_inputs(const std::uint8_t* data, std::size_t size);

/// The bytes as the summary.json `railcar rerun` reads (fuzz_app_entries.cpp):
/// parse_rerun_record must refuse them as bad input or return a run or sweep
/// of the recorded car whose arguments hold no option that decides where or
/// whether to write (--out, --force, --replace, --quiet are rerun's own).
void rerun_record(const std::uint8_t* data, std::size_t size);

}  // namespace railcar::fuzz
