#include "core/output/progress.hpp"

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace railcar {

namespace {

std::string eta_text(double seconds) {
  char buf[32];
  if (!std::isfinite(seconds)) return "?";
  if (seconds < 100) std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else std::snprintf(buf, sizeof buf, "%.0f min", seconds / 60);
  return buf;
}

}  // namespace

Progress::Progress(std::string label, bool quiet)
    : Progress(std::move(label), quiet ? Mode::none : isatty(STDERR_FILENO) ? Mode::bar : Mode::lines) {}

Progress::Progress(std::string label, Mode mode)
    : Progress(std::move(label), mode, [] { return std::chrono::steady_clock::now(); }, stderr) {}

Progress::Progress(std::string label, Mode mode, Clock clock, std::FILE* out)
    : label_(std::move(label)), mode_(mode), clock_(std::move(clock)), out_(out), start_(clock_()), last_draw_(start_) {}

void Progress::update(double fraction) {
  if (mode_ == Mode::none) return;
  fraction = std::fmin(std::fmax(fraction, 0.0), 1.0);
  const auto now = clock_();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : NAN;
  if (mode_ == Mode::lines) {
    // A long run still shows it is alive between its 10 % lines.
    const bool minute = now - last_draw_ >= std::chrono::seconds(60);
    if (fraction * 10 + 1e-9 < next_tenth_ && !minute) return;
    last_draw_ = now;
    int percent = static_cast<int>(100 * fraction);
    if (fraction * 10 + 1e-9 >= next_tenth_) {
      while (next_tenth_ <= fraction * 10 + 1e-9) ++next_tenth_;
      percent = 10 * (next_tenth_ - 1);  // the 10 % step reached, not the exact fraction: 10 %, 20 %, ...
    }
    std::fprintf(out_, "railcar %s: %3d%% done%s, %.1f s elapsed, ETA %s\n", label_.c_str(), percent,
                 sim_text(fraction).c_str(), elapsed, eta_text(eta).c_str());
    return;
  }
  // The bar: redrawn at most 10 times a second (and at the end).
  if (fraction < 1 && drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  drawn_ = true;
  constexpr int width = 30;
  const int filled = static_cast<int>(fraction * width);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(width - filled), '.');
  std::fprintf(out_, "\rrailcar %s [%s] %3.0f%%%s  ETA %-8s", label_.c_str(), bar.c_str(), 100 * fraction,
               sim_text(fraction).c_str(), eta_text(eta).c_str());
  std::fflush(out_);
}

std::string Progress::sim_text(double fraction) const {
  if (!(sim_duration_ > 0)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, " (t = %.4g of %.4g s)", fraction * sim_duration_, sim_duration_);
  return buf;
}

void Progress::finish() {
  if (mode_ == Mode::bar && drawn_) std::fputc('\n', out_);
  drawn_ = false;
}

}  // namespace railcar
