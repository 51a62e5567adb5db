// Replays, in the normal build (and under the sanitizers), every input kept in
// tests/fuzz/regressions/<target>/ (the crashes and slow inputs the fuzzers
// found, each fixed) and the seed corpora (the shipped assemblies and the
// bad-input corpus) through the fuzz targets' bodies: none may crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_entries.hpp"

namespace railcar {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// The regular files under `dir` (symbolic links and folders left out).
std::vector<fs::path> inputs(const fs::path& dir, const std::string& ext = "") {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::error_code ec;  // the bad-input corpus's symbolic-link loop has no status
    if (!e.is_symlink(ec) && e.is_regular_file(ec) && (ext.empty() || e.path().extension() == ext))
      out.push_back(e.path());
  }
  return out;
}

void replay(const std::vector<fs::path>& files, void (*target)(const std::uint8_t*, std::size_t)) {
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const auto b = bytes(f);
    target(b.data(), b.size());
  }
}

const fs::path kRegressions = RAILCAR_FUZZ_DIR "/regressions";

TEST(FuzzRegressions, AssemblyTextInputs) {
  replay(inputs(kRegressions / "assembly_text"), &fuzz::assembly_text);
  replay(inputs(RAILCAR_ASSEMBLIES_DIR, ".toml"), &fuzz::assembly_text);
  replay(inputs(RAILCAR_BAD_INPUTS_DIR, ".toml"), &fuzz::assembly_text);
}

TEST(FuzzRegressions, MeasuredCsvInputs) {
  replay(inputs(kRegressions / "measured_csv"), &fuzz::measured_csv);
  replay(inputs(RAILCAR_BAD_INPUTS_DIR, ".csv"), &fuzz::measured_csv);
}

TEST(FuzzRegressions, TrackParamInputs) { replay(inputs(kRegressions / "track_params"), &fuzz::track_params); }

TEST(FuzzRegressions, SetOverrideInputs) {
  replay(inputs(kRegressions / "set_overrides"), &fuzz::set_overrides);
  // scripts/fuzz.sh's seeds, and malformed paths (no '=', empty segments, an unclosed quote, binary).
  for (const std::string& seed : std::vector<std::string>{"body.ws.mass=1500\nparameters.KR=2e7", "connector.w.damping=1e4\nsolver.speed=9",
                                 "initial_state.\"ws.vertical\"=-0.001", "body..mass=1", "=", "body.\"ws=1",
                                 std::string("\0\xff.\x01=\x02", 6)}) {
    SCOPED_TRACE(seed);
    fuzz::set_overrides(reinterpret_cast<const std::uint8_t*>(seed.data()), seed.size());
  }
}

TEST(FuzzRegressions, OutFolderInputs) {
  replay(inputs(kRegressions / "out_folder"), &fuzz::out_folder);
  // Every combination of what exists, with a plain name and a staging-like one.
  for (int flags = 0; flags < 32; ++flags)
    for (const std::string name : {"out", "out.tmp-1", "keep", "a b$(x)`y`"}) {
      const std::string in = std::string(1, static_cast<char>(flags)) + name;
      SCOPED_TRACE(flags);
      SCOPED_TRACE(name);
      fuzz::out_folder(reinterpret_cast<const std::uint8_t*>(in.data()), in.size());
    }
}

TEST(FuzzRegressions, PlotInputs) { replay(inputs(kRegressions / "plot_inputs"), &fuzz::plot_inputs); }

TEST(FuzzRegressions, RerunRecordInputs) {
  replay(inputs(kRegressions / "rerun_record"), &fuzz::rerun_record);
  // Deep nesting (a recursive copy of 200 000 levels overflowed the stack), brackets inside strings,
  // and unbalanced text, made here rather than kept as files of their size.
  for (const std::string& in :
       {"{\"reproduce\":" + std::string(200000, '[') + std::string(200000, ']') + "}", std::string(300000, '{'),
        "{\"reproduce\":{\"command\":\"run\",\"arguments\":[\"" + std::string(100, '[') + "\"]}}",
        std::string(100000, ']') + "[", std::string("{\"reproduce\":{\"command\":\"\xff\xfe\"}}")}) {
    SCOPED_TRACE(in.substr(0, 40));
    fuzz::rerun_record(reinterpret_cast<const std::uint8_t*>(in.data()), in.size());
  }
}

}  // namespace
}  // namespace railcar
