#pragma once
// A profile law's contact table, made once per process for each profile pair
// and set of the keys it depends on (a car's wheelsets share one), for the
// profile laws' tabulate() (components/connectors/wheel_rail_profile.cpp,
// wheel_rail_elastic.cpp). In core/contact, not beside the laws' headers,
// because the compiled kernel embeds every header there and never needs this.
#include <algorithm>
#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "core/contact/profile.hpp"

namespace railcar {

class ProfileTableCache {
 public:
  /// Copies the table of (wheel, rail, keys) to out, computing it by
  /// compute() the first time; returns what is wrong with the profiles ("" if
  /// nothing): a BadProfile's own message, or the placement's.
  template <class Compute>
  std::string fill(const std::string& wheel, const std::string& rail, std::vector<double> keys, Compute&& compute,
                   double* out) {
    Key key{wheel, rail, std::move(keys)};
    std::vector<double> table;
    {
      std::lock_guard<std::mutex> lock(guard_);
      const auto it = known_.find(key);
      if (it != known_.end()) table = it->second;
    }
    if (table.empty()) {
      try {
        table = compute();
      } catch (const contact::BadProfile& e) {
        return e.what();
      } catch (const std::exception& e) {
        return std::string("the profiles '") + wheel + "' and '" + rail + "' as placed: " + e.what();
      }
      std::lock_guard<std::mutex> lock(guard_);
      known_.emplace(key, table);
    }
    std::copy(table.begin(), table.end(), out);
    return "";
  }

 private:
  using Key = std::tuple<std::string, std::string, std::vector<double>>;
  std::mutex guard_;
  std::map<Key, std::vector<double>> known_;
};

}  // namespace railcar
