// railcar.Model: a car file with its --set overrides, loaded and validated as
// the command line loads it (core/loader, core/case/analysis_model.hpp). It holds
// the overrides as `--set` texts, so that every use (a run, the modes) loads the
// file exactly as `railcar run FILE --set ...` would, and its messages are
// the command's (`--set:N:col: error: ...`). Every use reads the files again,
// so a Model also holds a hash of each file its load read (summary.json's
// reproduce.files): a use finding one changed refuses, rather than run a car
// other than the one its dofs, bodies and parameters describe.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "core/case/analysis_model.hpp"

namespace railcar::python {

class PyModel {
 public:
  /// Loads `file` with `sets` (PATH=VALUE texts); throws BadInput.
  PyModel(std::string file, std::vector<std::string> sets);

  const std::string& file() const { return file_; }
  const std::vector<std::string>& sets() const { return sets_; }
  /// The spec and the assembled model (the file's numerics, no kernel, not at its start).
  const AssemblySpec& spec() const { return loaded_->spec; }
  const Model& model() const { return loaded_->model; }

  /// Appends overrides; on bad input throws and the model is unchanged.
  void set(const std::vector<std::string>& more);

  /// The files the load read (the car file, its extends chain, truck files,
  /// a generator's data files), each with its FNV-1a hash as it was read.
  const std::vector<std::pair<std::string, std::string>>& files() const { return files_; }

  /// Throws BadInput naming the first of files() whose bytes are not those
  /// loaded (changed, replaced or gone). Every use that reads the files again
  /// calls it first.
  void check_unchanged() const;

 private:
  std::string file_;
  std::vector<std::string> sets_;
  std::shared_ptr<const AnalysisModel> loaded_;
  std::vector<std::pair<std::string, std::string>> files_;
};

/// `set=` of load/run/with_set as --set texts: a dict {path: value} (a bool as
/// true/false, a float by its shortest round-trip repr, a str as the command
/// line reads it: a TOML value, else the text as a string), a list of
/// "PATH=VALUE" strings, or None.
std::vector<std::string> set_texts(const pybind11::handle& set);

/// The same for `track_params=`, "KEY=VALUE" as --track-param takes them.
std::vector<std::string> key_value_texts(const pybind11::handle& values, const char* what);

/// The text of one value as the command line would be given it.
std::string value_text(const pybind11::handle& v);

/// Loading (the loader, plugin libraries and their registry, rail creation)
/// is serialised across threads, as `railcar sweep` serialises it; the runs
/// themselves are parallel.
std::mutex& load_mutex();

}  // namespace railcar::python
