#include "core/plugins/shared_random_track.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/util/private_cache.hpp"

namespace railcar {

SharedRandomTrack::SharedRandomTrack(std::vector<int> first_calls, double VEL, double DT, term::RandomTrackOptions o)
    : VEL_(VEL), DT_(DT), o_(o), first_calls_(std::move(first_calls)), index_(first_calls_.size(), 0), seed_(o.seed) {
  const auto [lo, hi] = std::minmax_element(first_calls_.begin(), first_calls_.end());
  // The lags' span, and the update's own sample: every axle's sample is
  // within the ring when it is read (the lead's newest, the rear's oldest).
  ring_.resize(first_calls_.empty() ? 1 : static_cast<size_t>(*hi - *lo) + 2);
}

namespace {
std::atomic<long> g_kept_samples_used{0};
}  // namespace

long SharedRandomTrack::kept_samples_used() { return g_kept_samples_used.load(); }

void SharedRandomTrack::make_sample(const double* RN) {
  ++made_;
  ring_[static_cast<size_t>((made_ - 1) % static_cast<long>(ring_.size()))] =
      filter_.call_with(VEL_, o_.track_class, DT_, o_.semi_gauge, o_.sine_amplitude, o_.sine_wavelength, RN);
}

void SharedRandomTrack::first_samples(long n) {
  if (made_ != 0 || n <= 0) return;
  if (o_.track_class != 4 && o_.track_class != 5 && o_.track_class != 6) return;  // sample() throws, as the listing STOPs
  // The key: the seed's bits (the chain of RAN values depends on nothing else).
  const std::string key(reinterpret_cast<const char*>(&o_.seed), sizeof o_.seed);
  constexpr size_t kEach = 3 * sizeof(double);  // RN[0], RN[1], the seed after them
  std::string table = read_kept("gauss", key, kMaxKeptSamples * kEach + (1 << 20)).value_or("");  // and its key
  if (table.size() % kEach != 0) table.clear();  // not a table of these numbers
  const long kept = std::min(n, static_cast<long>(table.size() / kEach));
  for (long k = 0; k < kept; ++k) {
    double v[3];
    std::memcpy(v, table.data() + k * kEach, sizeof v);
    seed_ = v[2];
    make_sample(v);
  }
  g_kept_samples_used += kept;
  const long drawn_to = std::min(n, kMaxKeptSamples);  // kept for the next process: the first kMaxKeptSamples
  const bool more = results_kept() && drawn_to > static_cast<long>(table.size() / kEach);
  if (more) table.resize(static_cast<size_t>(kept) * kEach);
  for (long k = kept; k < n; ++k) {
    double v[3];
    term::gauss(seed_, 2, v);
    v[2] = seed_;
    make_sample(v);
    if (more && k < drawn_to) table.append(reinterpret_cast<const char*>(v), sizeof v);
  }
  if (more) write_kept("gauss", key, table, 64);
}

const term::RailSample& SharedRandomTrack::sample(long k) {
  while (made_ < k) {
    ++made_;
    ring_[static_cast<size_t>((made_ - 1) % static_cast<long>(ring_.size()))] =
        filter_.call(VEL_, o_.track_class, DT_, o_.semi_gauge, o_.sine_amplitude, o_.sine_wavelength, seed_);
  }
  if (made_ - k >= static_cast<long>(ring_.size())) throw std::logic_error("SharedRandomTrack: sample left the ring");
  return ring_[static_cast<size_t>((k - 1) % static_cast<long>(ring_.size()))];
}

void SharedRandomTrack::update(double, bool first_call, double* z, double* zd) {
  // The lead axle's sample first: it makes the samples the others read.
  for (size_t i = 0; i < index_.size(); ++i) index_[i] += first_call ? first_calls_[i] : 1;
  if (first_call && !index_.empty()) first_samples(*std::max_element(index_.begin(), index_.end()));
  if (!index_.empty()) (void)sample(std::max(1L, *std::max_element(index_.begin(), index_.end())));
  for (size_t i = 0; i < index_.size(); ++i) {
    if (index_[i] == 0) {  // no call yet: the listing's rails are still zero
      z[2 * i] = zd[2 * i] = z[2 * i + 1] = zd[2 * i + 1] = 0.0;
      continue;
    }
    const term::RailSample& s = sample(index_[i]);
    z[2 * i] = s.YR, zd[2 * i] = s.YRD;
    z[2 * i + 1] = s.YL, zd[2 * i + 1] = s.YLD;
  }
}

}  // namespace railcar
