// What `railcar rerun` takes from a summary.json's "reproduce" record
// (core/case/run_record.hpp writes it; docs/cli.md "rerun"). A record is
// untrusted input, like a car file: anyone may have edited it or handed it
// over. So its text is bounded before it is parsed (size, nesting depth), and
// its argument vector may hold only the options a record is written with
// (case_arguments, run's history options, sweep_rerun): nothing that decides
// where or whether to write (--out, --force, --quiet are rerun's own), no
// --set or --unset of [plugins] (a library to load), and it must name the car
// its "assembly" and "files" name.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/output/json_text.hpp"

namespace railcar {

/// The largest summary.json rerun parses (a sweep of 10^5 cases records a few
/// MB), and the deepest nesting of arrays and objects (railcar writes 4).
constexpr std::size_t kMaxRecordBytes = std::size_t{64} << 20;
constexpr int kMaxRecordDepth = 64;

struct RerunRecord {
  std::string command;                 ///< "run" or "sweep"
  std::vector<std::string> arguments;  ///< the assembly, then its recorded options (each allowed)
  Json reproduce;                      ///< the whole "reproduce" object (cwd, files, versions)
};

/// The record in `text`, the contents of the file `file` (named in every
/// message); throws BadInput (exit 2) for text that is too large or too deep,
/// not JSON, without a record, or whose arguments are not a run or sweep of
/// the recorded car with recorded options only.
RerunRecord parse_rerun_record(const std::string& text, const std::string& file);

/// The deepest nesting of arrays and objects in JSON text, outside strings;
/// stops counting once it exceeds `limit` (so a long text costs one pass).
int json_nesting_depth(const std::string& text, int limit);

}  // namespace railcar
