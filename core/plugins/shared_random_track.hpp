// The listing's random track for railcar's own runs: its one RAILF1 sequence
// computed once and seen by every axle with that axle's index offset.
//
// The listing runs four copies of RAILF1 (RAILF1, RAILR1, RAILF2, RAILR2) from
// one seed: each copy's k-th output is the same sequence's sample k, and the
// copies differ only in how many calls they are ahead (the transport lags:
// NUM1, NUM2, NUM3 and 1 at the first FUNCT call, one more each rail update).
// Run copy by copy that is four serial chains of 24 RAN each a sample (a 5 s
// listing run: 2 x 35 000 samples at the start, then 4 a rail update); here
// the lead axle's chain runs once and the others read its samples from a ring
// that spans the lags. Every value is the copy's own bit for bit (the same
// filter, the same seed, the same number of calls); the reference port
// (tests/reference) keeps the listing's four copies (term::ListingRandomTrack).
//
// The first update's samples (the transport lags' pre-run: 35 000 for the
// listing car at 7 m/s and H = 1e-4) are one chain of 24 RAN each, whose every
// step waits for the one before: the Gaussian numbers of that chain depend on
// the seed alone (not on the speed, the step or the filter), so they are kept
// across processes (core/util/private_cache.hpp's read_kept, write_kept:
// gauss-HASH.bin, keyed by the code's identity and the seed's bits; the 64
// most recently used seeds, each up to kMaxKeptSamples samples), with the seed
// after each pair. A sample made from kept numbers is the filter's call_with
// on the numbers gauss would draw, bit for bit: the same numbers, the same
// filter step (docs/robustness.md, "Results kept across processes").
#pragma once

#include <vector>

#include "core/rail/listing/term_random.hpp"
#include "core/rail/listing/term_track.hpp"
#include "core/rail/rail_input.hpp"

namespace railcar {

class SharedRandomTrack : public RailInput {
 public:
  /// first_calls[i]: axle i's calls at the first update (front axle first;
  /// 0 leaves its rails at zero until the next update).
  SharedRandomTrack(std::vector<int> first_calls, double VEL, double DT, term::RandomTrackOptions o);
  /// z[2 i] = YR, z[2 i + 1] = YL of axle i, and their rates in zd.
  void update(double t, bool first_call, double* z, double* zd) override;

  /// Samples of the first update made from Gaussian numbers read back from the
  /// cache folder, in this process (tests).
  static long kept_samples_used();
  /// The most samples a seed's kept numbers hold (24 bytes each: 6 MiB, a
  /// pre-run down to 0.92 m/s for the listing car at H = 1e-4); with 64 seeds
  /// kept, at most 384 MiB of the cache folder (0.94 MB a seed at 7 m/s).
  static constexpr long kMaxKeptSamples = 1L << 18;

 private:
  const term::RailSample& sample(long k);  // the sequence's k-th output, k >= 1
  /// The first update's samples 1..n: numbers kept for this seed read back,
  /// the others drawn (and kept for the next process when more were drawn).
  void first_samples(long n);
  double VEL_, DT_;
  term::RandomTrackOptions o_;
  std::vector<int> first_calls_;
  std::vector<long> index_;  // each axle's calls so far
  term::RailShapeFilter filter_;
  double seed_;
  long made_ = 0;                     // samples made
  std::vector<term::RailSample> ring_;  // sample k at (k - 1) % ring_.size()
  void make_sample(const double* RN);   // sample made_ + 1 from its numbers
};

}  // namespace railcar
