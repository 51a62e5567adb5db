// The one error format of railcar: `file:line:col: error: <subject>: <message>`,
// e.g. `car.toml:12:5: error: connector 'sidebearer_L1': unknown body 'bolstr_1'`.
// Problems are collected, never thrown one at a time, so a user sees them all.
#pragma once

#include <string>
#include <vector>

namespace railcar {

struct SourcePos {
  std::string file;
  int line = 0, column = 0;
};

struct Diagnostic {
  SourcePos pos;
  std::string subject;  // "connector 'x'", "body 'carbody'", "" for file-level problems
  std::string message;
  std::string format() const;
};

class Diagnostics {
 public:
  void error(const SourcePos& pos, const std::string& subject, const std::string& message) {
    list_.push_back({pos, subject, message});
  }
  bool ok() const { return list_.empty(); }
  const std::vector<Diagnostic>& list() const { return list_; }
  /// All messages, one per line.
  std::string text() const;

 private:
  std::vector<Diagnostic> list_;
};

}  // namespace railcar
