// Helpers of the run-metrics tests: the assembled listing car, a synthetic
// step history fed to RunMetrics::record, and a small strict JSON reader (RFC 8259
// grammar for the one flat object write_metrics_json writes; no new dependency).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/run/run.hpp"
#include "core/run/run_metrics.hpp"

namespace railcar::test {

inline Model listing_car() {
  LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "listing_car.toml");
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  auto m = assemble(r.spec, diag);
  EXPECT_TRUE(m) << diag.text();
  return m ? *m : Model{};
}

/// Options that measure the listing car's one carbody (its body `carbody`,
/// role carbody by its type; the command line finds it with carbody_names).
inline MetricsOptions carbody_options() {
  MetricsOptions o;
  o.carbodies = {"carbody"};
  return o;
}

inline int index_of(const Model& m, const std::string& connector) {
  const int i = m.connector(connector).second;
  EXPECT_GE(i, 0) << connector;
  return i;
}

/// A hand-made step history on a real Model: y starts at q0 with zero rates,
/// every wheel carries total weight / 8, every other force is 0; t advances by
/// repeated addition of h, as the run loop does (t_new = t + h).
struct History {
  const Model& m;
  Data d;
  std::vector<double> y;
  double h, t = 0.0;

  History(const Model& model, double step) : m(model), d(model), y(initial_state(model)), h(step) {
    std::fill(d.force.all().begin(), d.force.all().end(), 0.0);
    std::fill(wheel().begin(), wheel().end(), total_weight(m) / 8.0);
  }
  std::span<double> force(ConnectorType type) { return d.force[static_cast<int>(type)]; }
  std::span<double> wheel() { return force(ConnectorType::wheel_rail_contact); }
  double& q(const std::string& dof) { return y[m.dof(dof)]; }
  /// Advance one step and record it.
  void step(RunMetrics& metrics) {
    t = t + h;
    metrics.record(t, y, d);
  }
};

/// A strict reader of one JSON object whose values are strings, numbers or
/// null (what write_metrics_json writes); nullopt if the text is not valid JSON
/// of that form. Numbers follow the JSON grammar (no NaN, Inf, leading '+' or '.').
struct JsonValue {
  bool is_null = false, is_string = false;
  double number = 0;
  std::string text;
};

class FlatJsonReader {
 public:
  explicit FlatJsonReader(const std::string& s) : s_(s) {}

  std::optional<std::map<std::string, JsonValue>> object() {
    std::map<std::string, JsonValue> out;
    ws();
    if (!eat('{')) return std::nullopt;
    ws();
    if (eat('}')) return finish(out);
    do {
      ws();
      std::string key;
      if (!string(key)) return std::nullopt;
      ws();
      if (!eat(':')) return std::nullopt;
      ws();
      JsonValue v;
      if (peek() == '"') {
        v.is_string = true;
        if (!string(v.text)) return std::nullopt;
      } else if (s_.compare(p_, 4, "null") == 0) {
        v.is_null = true;
        p_ += 4;
      } else if (!number(v.number)) {
        return std::nullopt;
      }
      if (!out.emplace(key, v).second) return std::nullopt;  // duplicate key
      ws();
    } while (eat(','));
    if (!eat('}')) return std::nullopt;
    return finish(out);
  }

 private:
  std::optional<std::map<std::string, JsonValue>> finish(std::map<std::string, JsonValue>& out) {
    ws();
    if (p_ != s_.size()) return std::nullopt;
    return out;
  }
  char peek() const { return p_ < s_.size() ? s_[p_] : '\0'; }
  bool eat(char c) {
    if (peek() != c) return false;
    ++p_;
    return true;
  }
  void ws() {
    while (p_ < s_.size() && (s_[p_] == ' ' || s_[p_] == '\n' || s_[p_] == '\t' || s_[p_] == '\r')) ++p_;
  }
  bool digits() {
    const size_t start = p_;
    while (std::isdigit(static_cast<unsigned char>(peek()))) ++p_;
    return p_ > start;
  }
  bool number(double& x) {
    const size_t start = p_;
    eat('-');
    if (eat('0')) {
    } else if (!digits()) {
      return false;
    }
    if (eat('.') && !digits()) return false;
    if (peek() == 'e' || peek() == 'E') {
      ++p_;
      if (!eat('+')) eat('-');
      if (!digits()) return false;
    }
    x = std::strtod(s_.substr(start, p_ - start).c_str(), nullptr);
    return true;
  }
  bool string(std::string& out) {
    if (!eat('"')) return false;
    while (p_ < s_.size()) {
      const char c = s_[p_++];
      if (c == '"') return true;
      if (static_cast<unsigned char>(c) < 0x20) return false;
      if (c == '\\') {
        const char e = peek();
        ++p_;
        if (e == 'u') {
          for (int k = 0; k < 4; ++k)
            if (!std::isxdigit(static_cast<unsigned char>(peek())) || p_++ >= s_.size()) return false;
          out += '?';
        } else if (std::string("\"\\/bfnrt").find(e) != std::string::npos && e != '\0') {
          out += e;
        } else {
          return false;
        }
      } else {
        out += c;
      }
    }
    return false;
  }
  const std::string& s_;
  size_t p_ = 0;
};

}  // namespace railcar::test
