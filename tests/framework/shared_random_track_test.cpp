// The listing's random track as railcar runs it (core/plugins/shared_random_track.hpp):
// one RAILF1 sequence read by every axle with its lag gives, bit for bit,
// what the listing's own four copies give (term::ListingRandomTrack) and what
// one copy per axle gives for another layout (six axles, the first-call
// counts of issue 13); and the first update's Gaussian numbers kept across
// processes give the samples drawn ones give.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/util/file_text.hpp"
#include "core/util/private_cache.hpp"

#include "core/plugins/shared_random_track.hpp"
#include "core/rail/listing/term_track.hpp"

namespace railcar {
namespace {

TEST(SharedRandomTrack, IsTheListingsFourCopiesBitForBit) {
  const term::AxleSpacing p{1.7018, 10.3124};
  const double VEL = 31.0, H = 1e-4;  // a fast run: a short pre-run keeps the test quick
  term::ListingRandomTrack listing(p, VEL, H);
  SharedRandomTrack shared({listing.NUM1(), listing.NUM2(), listing.NUM3(), 1}, VEL, H / 2.0, {});
  term::RailInputs r;
  double z[8], zd[8];
  for (int update = 0; update < 3000; ++update) {
    listing.update(0.0, update == 0, r);
    shared.update(0.0, update == 0, z, zd);
    const double want[8] = {r.ZRFR1, r.ZRFL1, r.ZRRR1, r.ZRRL1, r.ZRFR2, r.ZRFL2, r.ZRRR2, r.ZRRL2};
    const double want_d[8] = {r.ZRFR1D, r.ZRFL1D, r.ZRRR1D, r.ZRRL1D, r.ZRFR2D, r.ZRFL2D, r.ZRRR2D, r.ZRRL2D};
    for (int c = 0; c < 8; ++c) {
      ASSERT_EQ(z[c], want[c]) << "update " << update << ", channel " << c;
      ASSERT_EQ(zd[c], want_d[c]) << "update " << update << ", channel " << c;
    }
  }
}

TEST(SharedRandomTrack, IsOneCopyPerAxleBitForBitForAnotherLayout) {
  const std::vector<int> first = {1900, 1700, 1200, 700, 500, 1};
  const double VEL = 20.0, DT = 5e-5;
  const term::RandomTrackOptions o;
  SharedRandomTrack shared(first, VEL, DT, o);
  std::vector<term::RailShapeFilter> copies(first.size());
  std::vector<double> seeds(first.size(), o.seed);
  std::vector<double> z(2 * first.size()), zd(2 * first.size());
  for (int update = 0; update < 2000; ++update) {
    shared.update(0.0, update == 0, z.data(), zd.data());
    for (size_t i = 0; i < first.size(); ++i) {
      term::RailSample s;
      for (int n = update == 0 ? first[i] : 1; n > 0; --n)
        s = copies[i].call(VEL, o.track_class, DT, o.semi_gauge, o.sine_amplitude, o.sine_wavelength, seeds[i]);
      ASSERT_EQ(z[2 * i], s.YR) << "update " << update << ", axle " << i;
      ASSERT_EQ(zd[2 * i], s.YRD);
      ASSERT_EQ(z[2 * i + 1], s.YL);
      ASSERT_EQ(zd[2 * i + 1], s.YLD);
    }
  }
}

/// `updates` updates of the listing's layout at VEL (H = 1e-4): every channel's z and zd.
std::vector<double> listing_rails(double VEL, int updates) {
  const term::AxleSpacing p{1.7018, 10.3124};
  const term::ListingRandomTrack listing(p, VEL, 1e-4);
  SharedRandomTrack shared({listing.NUM1(), listing.NUM2(), listing.NUM3(), 1}, VEL, 1e-4 / 2.0, {});
  std::vector<double> out;
  double z[8], zd[8];
  for (int update = 0; update < updates; ++update) {
    shared.update(0.0, update == 0, z, zd);
    out.insert(out.end(), z, z + 8);
    out.insert(out.end(), zd, zd + 8);
  }
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(SharedRandomTrack, KeptGaussianNumbersGiveTheDrawnSamplesBitForBit) {
  ASSERT_FALSE(code_identity().empty()) << "no build-id: nothing is kept, so this test would test nothing";
  namespace fs = std::filesystem;
  std::string tmpl = (fs::temp_directory_path() / "railcar_gauss_kept_XXXXXX").string();
  ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
  const char* old = std::getenv("RAILCAR_CACHE_DIR");
  const std::optional<std::string> was = old ? std::optional<std::string>(old) : std::nullopt;
  ::setenv("RAILCAR_CACHE_DIR", tmpl.c_str(), 1);
  auto drawn = [](double VEL) {  // every number drawn, as before anything was kept
    ::setenv("RAILCAR_RESULT_CACHE", "0", 1);
    std::vector<double> r = listing_rails(VEL, 200);
    ::unsetenv("RAILCAR_RESULT_CACHE");
    return r;
  };
  // 31 m/s first (a short pre-run, kept), then 20 m/s (longer: the kept numbers
  // and more drawn, which extend them), then 31 m/s again (a prefix of them).
  for (const double VEL : {31.0, 20.0, 31.0}) {
    const std::vector<double> want = drawn(VEL);
    const long before = SharedRandomTrack::kept_samples_used();
    EXPECT_TRUE(same_bits(listing_rails(VEL, 200), want)) << VEL << " m/s, the first process";
    const long used = SharedRandomTrack::kept_samples_used();
    EXPECT_TRUE(same_bits(listing_rails(VEL, 200), want)) << VEL << " m/s, a later process";
    const term::ListingRandomTrack listing({1.7018, 10.3124}, VEL, 1e-4);
    EXPECT_EQ(SharedRandomTrack::kept_samples_used() - used, listing.NUM1()) << VEL << " m/s: its pre-run is kept";
    EXPECT_GE(used, before);
  }
  // The control: the kept numbers are what a later run uses (one changed, its rails change).
  fs::path file;
  for (const auto& e : fs::directory_iterator(tmpl))
    if (e.path().filename().string().rfind("gauss-", 0) == 0) file = e.path();
  ASSERT_FALSE(file.empty());
  std::string text = read_file_text(file);
  text[text.size() - 24] ^= 0x10;  // the last kept sample's first Gaussian number
  fs::remove(file);
  write_new_file(file, text);
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  EXPECT_FALSE(same_bits(listing_rails(20.0, 1), drawn(20.0))) << "the kept numbers were not used";
  if (was) ::setenv("RAILCAR_CACHE_DIR", was->c_str(), 1);
  else ::unsetenv("RAILCAR_CACHE_DIR");
  std::error_code ec;
  fs::remove_all(tmpl, ec);
}

}  // namespace
}  // namespace railcar
