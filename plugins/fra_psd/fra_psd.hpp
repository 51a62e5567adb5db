// fra_psd: FRA track classes 1-6 as a random rail profile, vertical profile and
// crosslevel, synthesised from the Hamid and Yang (1981) power spectral densities
// by a sum of cosines with seeded random phases (docs/track-inputs.md).
//
// Conventions (all SI):
//  - Omega [rad/m] = 2 pi / wavelength; PSDs are one-sided in Omega, in
//    m^2/(rad/m): the variance of a signal is the integral of its PSD over
//    0 < Omega < infinity.
//  - Vertical profile v(s) (the mean of the two rails):
//      S_v(Omega) = k A_v Omega_c^2 / (Omega^2 (Omega^2 + Omega_c^2)).
//  - Crosslevel c(s) = z_right - z_left, a height difference in metres:
//      S_c(Omega) = 4 k A_v Omega_c^2 / ((Omega^2 + Omega_c^2)(Omega^2 + Omega_s^2)).
//  - Rails: z_left = v - c/2, z_right = v + c/2; v and c independent.
//  - k is the safety factor (0.25 by default, the usual value).
//  - Lateral (issue 25; options `alignment`, `gauge`): a second track of the
//    same kind (FraPsdOptions::lateral) whose two signals are the alignment
//    a(s) = (y_left + y_right) / 2, of the vertical profile's form with A_a,
//      S_a(Omega) = k A_a Omega_c^2 / (Omega^2 (Omega^2 + Omega_c^2)),
//    and the gauge variation g(s) = y_left - y_right (wider: positive), of
//    the crosslevel's form and A_v, S_g = S_c; y_left = a + g/2,
//    y_right = a - g/2. Its phases come from their own stream (seed xor
//    kLateralStream), so switching it on leaves the vertical rails' bits alone.
#pragma once

#include <atomic>
#include <complex>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "fra_psd/node_blocks.hpp"
#include "railcar/rail_profile.hpp"

namespace railcar::fra_psd {

/// One row of the FRA table, converted to SI: A_v [m^2 rad/m] (the table's
/// cm^2 rad/m times 1e-4), Omega_s, Omega_c [rad/m].
struct FraClass {
  double A_v = 0, Omega_s = 0, Omega_c = 0;
  double A_a = 0;  // alignment [m^2 rad/m] (docs/track-inputs.md: not verified against the report)
};

/// The lateral track's phase stream: seed xor this (the golden-ratio constant
/// of splitmix64, an arbitrary fixed odd number).
inline constexpr std::uint64_t kLateralStream = 0x9E3779B97F4A7C15ULL;

/// The table row of FRA class 1..6; throws std::invalid_argument otherwise.
FraClass fra_class(int track_class);

/// S_v and S_c above [m^2/(rad/m)] at Omega > 0 [rad/m], factor k.
double vertical_psd(const FraClass& c, double k, double Omega);
double crosslevel_psd(const FraClass& c, double k, double Omega);
/// S_a (alignment) and S_g (gauge variation) [m^2/(rad/m)] at Omega > 0.
double alignment_psd(const FraClass& c, double k, double Omega);
double gauge_psd(const FraClass& c, double k, double Omega);

/// How the node tables are made (docs/track-inputs.md, "What is made when"):
/// `blocks` (the default since 2026-12-24), each block of nodes as a run
/// needs it (fra_psd/node_blocks.hpp); `period`, the whole period by one
/// M-point FFT, the tables of fra_psd 1.1 and earlier bit for bit. The two
/// agree to rounding (the same lines and phases: the same track).
enum class Table { blocks, period };

struct FraPsdOptions {
  int track_class = 4;           // FRA class, 1..6
  std::uint64_t seed = 1;        // seeds std::mt19937_64 directly
  double min_wavelength = 1.5;   // [m] shortest wavelength synthesised
  double max_wavelength = 300.0; // [m] longest wavelength synthesised
  double safety_factor = 0.25;   // k [-], > 0
  double grid_step = 0.05;       // [m] tabulation step h, <= min_wavelength / 10
  double repeat_length = 10000.0;// [m] the profile repeats after L_p >= this
  bool vertical = true;          // false: v = 0 (its phases are still drawn)
  bool crosslevel = true;        // false: c = 0
  Table table = Table::blocks;
  /// The lateral pair instead (alignment as the first signal, gauge as the
  /// second; `vertical`, `crosslevel` then switch those), from its own phase stream.
  bool lateral = false;
  double alignment_roughness = 0; // A_a [m^2 rad/m]; 0: the class's (lateral only)
};

/// One cosine of the sum: amplitude * cos(omega * s + phase).
struct SpectralLine {
  double omega = 0;      // [rad/m]
  double amplitude = 0;  // [m]; amplitude^2 / 2 = integral of the PSD over the line's bin
  double phase = 0;      // [rad], uniform in [0, 2 pi)
};

class FraPsdTrack : public RailProfile {
 public:
  /// Validates the options (std::invalid_argument naming the option) and draws
  /// the phases. The tables (the period's, or the blocks a run samples) are
  /// made at the first sampling (once, thread-safe), so that a profile made
  /// only to check a run's options costs no table.
  explicit FraPsdTrack(const FraPsdOptions& o);

  /// Cubic Hermite interpolation of the tabulated v, c and their exact slopes;
  /// periodic with period() (defined for every s). Each cell's cubic is formed
  /// from the tables when it is needed (FraPsdWindow keeps a run's cells).
  RailPoint at(double s) const override;
  void sample(const double* s, int n, RailPoint* out) const override;

  const FraPsdOptions& options() const { return o_; }
  /// Lines on the uniform grid Omega_k = k * line_spacing(), bins clipped to the band.
  const std::vector<SpectralLine>& vertical_lines() const { return vertical_; }
  const std::vector<SpectralLine>& crosslevel_lines() const { return crosslevel_; }
  double period() const { return period_; }              // L_p = M h [m]
  double line_spacing() const { return line_spacing_; }  // 2 pi / L_p [rad/m]
  std::size_t cells() const { return M_; }               // M, cells per period
  double grid_step() const { return o_.grid_step; }      // h [m]
  /// The tabulated values at s = j h, j = 0..M (M+1 values, the last equal to the
  /// first; for tests and diagnostics: with `table = blocks` every block is made).
  const std::vector<double>& vertical_table() const;
  const std::vector<double>& crosslevel_table() const;

  /// Whether any table is made (at the first sampling, not before).
  bool tabulated() const;
  /// `table = blocks`: the blocks made so far, and the nodes a block holds.
  std::size_t blocks_made() const { return blocks_ ? blocks_->blocks_made() : 0; }
  std::size_t block_nodes() const { return blocks_ ? blocks_->block_nodes() : M_; }
  /// Bytes held by the lines and the tables made (for the plugin's cache).
  std::size_t bytes() const;

  /// Cell j's cubic (0 <= j < M) in powers of t = s / h - j, rails interleaved:
  /// c_p of the left rail at 2 p, of the right at 2 p + 1 (8 doubles).
  void cell(std::size_t j, double* c) const;

 private:
  friend class FraPsdWindow;
  void tabulate() const;
  /// Node j's value + i slope of both signals (0 <= j < M).
  void node(std::size_t j, std::complex<double>& v, std::complex<double>& c) const;
  RailPoint evaluate(double s, const double* window, long first, long count) const;
  FraPsdOptions o_;
  double period_ = 0, line_spacing_ = 0;
  std::size_t M_ = 0;
  double inv_h_ = 0, inv_M_ = 0;  // 1/h and 1/M: at() runs 8 times a step; divisions are slow
  std::vector<SpectralLine> vertical_, crosslevel_;
  std::unique_ptr<NodeBlocks> blocks_;  // table = blocks
  // table = period: made once, at the first use: each signal's value (real
  // part) and slope (imaginary part) at s = j h, j = 0..M-1, as the inverse FFT leaves them.
  mutable std::atomic<bool> tabulated_{false};  // as FraPsdWindow::formed_
  mutable std::once_flag tabulating_, listed_;
  mutable std::vector<std::complex<double>> v_, c_;
  mutable std::vector<double> zv_, zc_;  // M+1 values, for vertical_table(), crosslevel_table()
};

/// A run's view of a shared FraPsdTrack: the cells over the distances the run
/// samples, [first_s, last_s] (the rear axle at t = 0 to the lead axle at the
/// end: the axle lags included), formed once at the first sampling; any other
/// s is the track's own at(). Every value is the track's at(s) bit for bit
/// (the same cell index, the same cubic, the same arithmetic): a short run
/// and a long run on one seed see the same rails over their common distance.
class FraPsdWindow : public RailProfile {
 public:
  FraPsdWindow(std::shared_ptr<const FraPsdTrack> track, double first_s, double last_s);
  RailPoint at(double s) const override;
  void sample(const double* s, int n, RailPoint* out) const override;
  /// Every lane's windows (each non-null profiles[l] a FraPsdWindow, the
  /// host's contract) in one call: each lane's axles at once, four distances
  /// to a vector (the cell search and the cubics, AVX2 where the CPU has it),
  /// the same operations in the same order as at() on each distance, so each
  /// lane's sample() bit for bit.
  void sample_lanes(const RailProfile* const* profiles, int lanes, const double* s, int n,
                    RailPoint* out) const override;
  /// The same as rows of lanes (RailProfile::sample_lane_rows): the lanes of
  /// one axle as one vector, each lane through its own window (a row of 8
  /// lanes one AVX-512 register where the CPU has it, else rows of 4, AVX2
  /// where the CPU has it: each lane's cell loaded whole and the lanes'
  /// cells transposed into one vector a coefficient); a lane whose distance
  /// is outside its window, or a row with a lane left out, through at()'s
  /// evaluate() lane by lane. The same operations in the same order as at()
  /// on each lane, so its bits; the lateral rows are 0, as sample()'s.
  bool sample_lane_rows(const RailProfile* const* profiles, int lanes, const double* s, int n,
                        const RailRows& out) const override;
  long first_cell() const { return first_; }
  long cell_count() const { return count_; }

 private:
  void form() const;
  /// The rails at the n distances s through one window's cells (cells
  /// first .. first + count - 1 of track t): evaluate()'s operations on each
  /// distance, four distances to a vector where all four fall in the window,
  /// evaluate() itself for the others. sample() and sample_lanes() both.
  static void sample_cells(const FraPsdTrack& t, const double* cells, long first, long count, const double* s, int n,
                           RailPoint* out);
  /// sample_lane_rows for up to 8 lanes w[0 .. m) (null: left out), their
  /// distances s[i s_stride + k], the rows `out` from lane w[0]'s entries on.
  static void rows_of(const FraPsdWindow* const* w, int m, const double* s, long s_stride, int n, const RailRows& out);
  /// A row of 4 lanes (none left out), all n axles: the vector pass.
  static void rows4(const FraPsdWindow* const* w, const double* s, long s_stride, int n, const RailRows& out);
  /// A row of 8 (none left out) as one AVX-512 register (the CPU has AVX-512F).
  static void rows8_avx512(const FraPsdWindow* const* w, const double* s, long s_stride, int n, const RailRows& out);
  /// Lane k's axle i through evaluate(), into its entries of the rows.
  static void row_entry(const FraPsdWindow& w, double s, int i, int k, const RailRows& out);
  std::shared_ptr<const FraPsdTrack> t_;
  long first_ = 0, count_ = 0;  // cells first_ .. first_ + count_ - 1 of the period (no wrap)
  // formed_ is read on every sampling: a plain acquire load (std::call_once
  // alone costs a thread-local set-up per call with libstdc++).
  mutable std::atomic<bool> formed_{false};
  mutable std::once_flag forming_;
  mutable std::vector<double> cells_;  // 8 a cell, as FraPsdTrack::cell
};

/// The run's rails with lateral geometry: the vertical window's heights and a
/// lateral track's (FraPsdOptions::lateral) alignment and gauge variation,
/// y_left = a + g/2, y_right = a - g/2 with their slopes. The vertical fields
/// are the vertical window's, bit for bit.
class FraPsdRails : public RailProfile {
 public:
  FraPsdRails(std::unique_ptr<FraPsdWindow> vertical, std::unique_ptr<FraPsdWindow> lateral)
      : v_(std::move(vertical)), l_(std::move(lateral)) {}
  RailPoint at(double s) const override;
  void sample(const double* s, int n, RailPoint* out) const override;
  /// The lanes' vertical windows in one call, then their lateral ones
  /// (FraPsdWindow::sample_lanes): each lane's sample() bit for bit.
  void sample_lanes(const RailProfile* const* profiles, int lanes, const double* s, int n,
                    RailPoint* out) const override;

 private:
  static void lateral_from(const RailPoint& lat, RailPoint& p);
  std::unique_ptr<FraPsdWindow> v_, l_;
};

/// The tracks the plugin keeps for the process (fra_psd.cpp): the most recent
/// up to this many bytes of lines and tables, and any other still in use.
inline constexpr std::size_t kKeptBytes = std::size_t{256} << 20;

/// The one FraPsdTrack of these options in this process, made if none is kept
/// or in use (throws std::invalid_argument for bad options), so that a seed's
/// lines and blocks are made once per process: by a sweep's plan, and reused
/// by its cases.
std::shared_ptr<const FraPsdTrack> shared_track(const FraPsdOptions& o);

}  // namespace railcar::fra_psd
