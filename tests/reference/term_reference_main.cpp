// term_reference: runs the C++ port of the TERM listing.
//   term_reference VEL H XT NFACT [--params listing|table4|table3] [--no-stucki]
//                  [--track random|harmonic AMP PERIOD|flat] [--class 4|5|6] [--seed S]
//                  [--semi-gauge A] [--sine AMP WLENG]
//                  [--out DIR] [--quiet]
// VEL, H, XT, NFACT are the listing's four interactive inputs, in its order.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "term_run.hpp"

namespace fs = std::filesystem;

namespace {

const char* kUsage =
    "usage: term_reference VEL H XT NFACT [--params listing|table4|table3] [--no-stucki]\n"
    "                      [--track random|harmonic AMP PERIOD|flat] [--class 4|5|6] [--seed S]\n"
    "                      [--semi-gauge A] [--sine AMP WLENG]\n"
    "                      [--out DIR] [--quiet]\n"
    "  VEL vehicle speed [m/s], H step [s], XT duration [s], NFACT output every NFACT steps\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double parse_double(const std::string& what, const std::string& s) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v)) throw UsageError(what + ": not a finite number: '" + s + "'");
  return v;
}

long parse_long(const std::string& what, const std::string& s) {
  size_t used = 0;
  long v = 0;
  try {
    v = std::stol(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size()) throw UsageError(what + ": not an integer: '" + s + "'");
  return v;
}

/// Writes text to path via a temporary file and a rename, so that a reader never
/// sees a half-written file and an earlier complete file survives a failure.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
    f << text;
    f.flush();
    if (!f) throw std::runtime_error("write failed: " + tmp.string());
  }
  fs::rename(tmp, path);
}

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// For the human summary: enough digits to recognise the input, no noise.
std::string short_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() < 4) throw UsageError("expected VEL H XT NFACT");
    term::RunOptions run;
    run.VEL = parse_double("VEL", args[0]);
    run.H = parse_double("H", args[1]);
    run.XT = parse_double("XT", args[2]);
    const long nfact = parse_long("NFACT", args[3]);
    if (!(run.VEL > 0)) throw UsageError("VEL must be positive");
    if (!(run.H > 0)) throw UsageError("H must be positive");
    if (!(run.XT > 0)) throw UsageError("XT must be positive");
    if (nfact < 1 || nfact > 1000000000) throw UsageError("NFACT must be a positive integer");
    run.NFACT = static_cast<int>(nfact);

    std::string params = "listing", track_name = "random", out_dir;
    bool stucki = true, quiet = false;
    term::RandomTrackOptions random;
    term::HarmonicTrackOptions harmonic;
    for (size_t i = 4; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto next = [&](const std::string& what) {
        if (i + 1 >= args.size()) throw UsageError(a + ": missing " + what);
        return args[++i];
      };
      if (a == "--params") {
        params = next("parameter set");
      } else if (a == "--no-stucki") {
        stucki = false;
      } else if (a == "--track") {
        track_name = next("track name");
        if (track_name == "harmonic") {
          harmonic.amplitude = parse_double("harmonic AMP", next("AMP"));
          harmonic.period = parse_double("harmonic PERIOD", next("PERIOD"));
          if (!(harmonic.period > 0)) throw UsageError("harmonic PERIOD must be positive");
        } else if (track_name != "random" && track_name != "flat") {
          throw UsageError("unknown track '" + track_name + "' (random, harmonic AMP PERIOD, flat)");
        }
      } else if (a == "--class") {
        random.track_class = static_cast<int>(parse_long("--class", next("track class")));
        if (random.track_class < 4 || random.track_class > 6) throw UsageError("--class must be 4, 5 or 6");
      } else if (a == "--seed") {
        random.seed = parse_double("--seed", next("seed"));
      } else if (a == "--semi-gauge") {
        random.semi_gauge = parse_double("--semi-gauge", next("semi-gauge A [m]"));
        if (!(random.semi_gauge > 0)) throw UsageError("--semi-gauge must be positive");
      } else if (a == "--sine") {
        random.sine_amplitude = parse_double("--sine AMP", next("AMP [m]"));
        random.sine_wavelength = parse_double("--sine WLENG", next("WLENG [m]"));
        if (!(random.sine_wavelength >= 0)) throw UsageError("--sine WLENG must be >= 0 (0: no sine)");
      } else if (a == "--out") {
        out_dir = next("directory");
      } else if (a == "--quiet") {
        quiet = true;
      } else {
        throw UsageError("unknown option '" + a + "'");
      }
    }

    term::Parameters p = term::parameters_by_name(params);
    if (!stucki) term::remove_stucki_dampers(p);
    std::unique_ptr<term::TrackInput> track;
    std::string track_text;
    if (track_name == "random") {
      track = std::make_unique<term::ListingRandomTrack>(p, run.VEL, run.H, random);
      track_text = "class-" + std::to_string(random.track_class) + " random track (listing shape filter, seed " +
                   short_number(random.seed) + ")";
    } else if (track_name == "harmonic") {
      track = std::make_unique<term::HarmonicTrack>(p, run.VEL, harmonic);
      track_text = "harmonic rectified sine, amplitude " + short_number(harmonic.amplitude) + " m, period " +
                   short_number(harmonic.period) + " m, rails staggered by a half cycle";
    } else {
      track = std::make_unique<term::FlatTrack>();
      track_text = "level track (no input)";
    }

    std::ostringstream hist;
    const auto& names = term::state_names();
    if (!out_dir.empty()) {
      hist << "t";
      for (const auto& n : names) hist << ',' << n;
      for (const char* n : {"ZRFR1", "ZRFL1", "ZRRR1", "ZRRL1", "ZRFR2", "ZRFL2", "ZRRR2", "ZRRL2"}) hist << ',' << n;
      for (const char* n : {"FWRFR1", "FWRFL1", "FWRRR1", "FWRRL1", "FWRFR2", "FWRFL2", "FWRRR2", "FWRRL2"})
        hist << ',' << n;
      for (const char* n : {"FCBR1", "FCBL1", "FCBR2", "FCBL2"}) hist << ',' << n;
      hist << '\n';
    }
    auto on_output = [&](const term::StepView& v) {
      if (out_dir.empty()) return;
      hist << g17(v.t);
      for (double y : v.Y) hist << ',' << g17(y);
      const auto& r = v.rail;
      for (double z : {r.ZRFR1, r.ZRFL1, r.ZRRR1, r.ZRRL1, r.ZRFR2, r.ZRFL2, r.ZRRR2, r.ZRRL2}) hist << ',' << g17(z);
      for (double f : v.forces.wheel_rail()) hist << ',' << g17(f);
      for (double f : v.forces.sidebearer()) hist << ',' << g17(f);
      hist << '\n';
    };

    const term::State Y0 = term::listing_Y0();
    const term::RunResult res = term::run(p, *track, run, Y0, on_output);

    for (double y : res.Y)
      if (!std::isfinite(y)) throw std::runtime_error("the run produced a non-finite state (NaN or Inf)");

    if (!out_dir.empty()) {
      fs::create_directories(out_dir);
      std::ostringstream ymax;
      ymax << "index,name,ymax,tmax\n";
      for (int i = 0; i < term::NSTATE; ++i)
        ymax << (i + 1) << ',' << names[i] << ',' << g17(res.YMAX[i]) << ',' << g17(res.TMAX[i]) << '\n';
      write_atomically(fs::path(out_dir) / "ymax.csv", ymax.str());
      write_atomically(fs::path(out_dir) / "history.csv", hist.str());
    }

    if (!quiet) {
      const double static_load = term::total_weight(p) / 8.0;
      static const char* wheel[8] = {"FR1", "FL1", "RR1", "RL1", "FR2", "FL2", "RR2", "RL2"};
      int kmax = 0;
      for (int k = 1; k < 8; ++k)
        if (res.wheel_force_max[k] > res.wheel_force_max[kmax]) kmax = k;
      const double roll = res.YMAX[6];
      std::printf("TERM reference port: %s car, Stucki dampers %s, %s\n", p.source.c_str(), stucki ? "on" : "off",
                  track_text.c_str());
      std::printf("  speed %g m/s, step %g s, duration %g s (%ld steps)\n", run.VEL, run.H, run.XT, res.steps);
      std::printf("  max carbody roll        %+.5f rad (%+.3f deg) at t = %.4f s\n", roll,
                  roll * 180.0 / std::numbers::pi, res.TMAX[6]);
      std::printf("  max carbody bounce      %+.5f m from Y0 at t = %.4f s\n", res.YMAX[0], res.TMAX[0]);
      std::printf("  peak wheel/rail force   %.3f x static (%.1f kN at wheel %s; static %.1f kN = total weight / 8)\n",
                  res.wheel_force_max[kmax] / static_load, res.wheel_force_max[kmax] / 1e3, wheel[kmax],
                  static_load / 1e3);
      std::printf("  wall time               %.3f s\n", res.wall_seconds);
      if (!out_dir.empty())
        std::printf("  wrote %s and %s\n", (fs::path(out_dir) / "ymax.csv").c_str(),
                    (fs::path(out_dir) / "history.csv").c_str());
    }
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "term_reference: error: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "term_reference: error: %s\n", e.what());
    return 1;
  }
}
