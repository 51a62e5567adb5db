// The command line's fuzz targets (fuzz_entries.hpp): the --out folder handling
// (core/output/staged_output.hpp), plot's inputs (core/plotting/plot_data.hpp) and
// rerun's record (core/case/rerun_record.hpp). A
// broken invariant aborts (the fuzzer's crash), as a crash would.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "core/util/exit_codes.hpp"
#include "core/plotting/plot_data.hpp"
#include "core/case/rerun_record.hpp"
#include "core/output/staged_output.hpp"
#include "fuzz_entries.hpp"

namespace railcar::fuzz {

namespace fs = std::filesystem;

namespace {

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

long dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

}  // namespace

void out_folder(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const unsigned flags = data[0];
  std::string name;
  for (std::size_t i = 1; i < size && name.size() < 64; ++i)
    if (data[i] != '/' && data[i] != 0) name += static_cast<char>(data[i]);
  if (name.empty() || name == "." || name == "..") return;  // not a folder name in `work`
  const fs::path root = fs::temp_directory_path() / ("railcar-fuzz-out-" + std::to_string(getpid()));
  const fs::path work = root / "work", dir = work / name;
  fs::remove_all(root);
  fs::create_directories(work);
  put(root / "outside", "outside");  // never touched
  put(work / "keep", "keep");        // a sibling of the user's: never touched
  const bool force = flags & 1;
  bool users = false;
  if (name != "keep") {
    if (flags & 2) {  // a previous railcar output
      fs::create_directories(dir);
      put(dir / kOutputMarker, kOutputMarkerText);
      put(dir / "summary.json", "old");
    }
    if (flags & 4) {  // the user's file in it (not railcar's without the marker)
      fs::create_directories(dir);
      put(dir / "notes", "user");
      users = !(flags & 2);
    }
    if ((flags & 24) == 8) put(dir, "a file");
    if (flags & 16) {  // stale staging folders of a dead process, one without the marker
      const std::string pid = std::to_string(dead_pid());
      fs::create_directories(work / (name + ".tmp-" + pid));
      put(work / (name + ".tmp-" + pid) / kOutputMarker, kOutputMarkerText);
      fs::create_directories(work / (name + ".old-" + pid + "0"));
      put(work / (name + ".old-" + pid + "0") / "notes", "user");
    }
  }
  const bool was_file = fs::is_regular_file(dir);
  bool committed = false;
  try {
    StagedOutput o(dir, force);
    o.write("summary.json", "new");
    committed = o.commit();
  } catch (const BadInput&) {
  }
  require(slurp(root / "outside") == "outside", "a file outside the output's folder changed");
  if (name != "keep") require(slurp(work / "keep") == "keep", "a sibling of the output changed");
  if (was_file) require(!committed && fs::is_regular_file(dir), "a file named as --out was replaced");
  if (users && !force) require(slurp(dir / "notes") == "user", "a user's folder was replaced without --force");
  if (committed) require(slurp(dir / "summary.json") == "new" && is_railcar_output(dir), "a commit left no whole output");
  if (flags & 16)
    for (const auto& e : fs::directory_iterator(work))
      if (e.path().filename().string().find(".old-") != std::string::npos && !is_railcar_output(e.path()))
        require(slurp(e.path() / "notes") == "user", "a staging-like folder without the marker was removed");
  fs::remove_all(root);
}

void plot_inputs(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = bytes.find('\0');
  const std::string csv = bytes.substr(0, cut);
  std::vector<std::string> patterns;
  if (cut != std::string::npos) {
    std::stringstream ss(bytes.substr(cut + 1));
    for (std::string p; std::getline(ss, p);) patterns.push_back(p);
  }
  const CsvTable t = parse_csv(csv);
  for (const bool history : {true, false}) {
    std::vector<Figure> figures;
    PlotInput in;
    in.label = history ? "fuzz'dir`x`" : "fuzz\ndir";
    (history ? in.history : in.sweep) = t;
    if (!history) in.stats = t;  // the same text as sweep-stats.csv too
    try {
      figures = history ? history_figures({in}, patterns) : std::vector<Figure>{sweep_figure({in}, patterns)};
    } catch (const BadInput&) {
      continue;
    }
    for (const Figure& f : figures) {
      const std::string script = figure_script(f, "pngcairo");
      std::stringstream lines(script);
      for (std::string l; std::getline(lines, l);) {
        require(l.rfind("set ", 0) == 0 || l.rfind("plot ", 0) == 0 || l.rfind("unset ", 0) == 0,
                "a gnuplot script line that is not one of railcar's commands");
        require(std::count(l.begin(), l.end(), '\'') % 2 == 0, "an unbalanced gnuplot string");
        bool in_string = false;  // gnuplot substitutes `...` and @macros outside single quotes only
        for (const char ch : l) {
          if (ch == '\'') in_string = !in_string;
          else if (!in_string) require(ch != '`' && ch != '@' && ch != '"', "a backquote, macro or double quote outside a string");
        }
      }
      for (const auto& [name, dat] : figure_data(f)) {
        require(name.find('/') == std::string::npos && name.rfind(".dat") == name.size() - 4, "a data file outside the folder");
        std::stringstream rows(dat);
        for (std::string r; std::getline(rows, r);) {
          std::stringstream words(r);
          std::size_t w = 0;
          for (std::string x; words >> x; ++w) {
            char* end = nullptr;
            std::strtod(x.c_str(), &end);
            require(x == "NaN" || *end == '\0', "a data field that is not a number");
          }
          require(w == 5, "a data row of the wrong width");
        }
      }
      require(f.file.find('/') == std::string::npos && f.file.find("..") != 0, "a PNG name outside the folder");
    }
  }
}

void rerun_record(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  RerunRecord r;
  try {
    r = parse_rerun_record(text, "summary.json");
  } catch (const BadInput&) {
    return;  // the documented refusal
  }
  require(r.command == "run" || r.command == "sweep", "a record accepted for another command");
  require(!r.arguments.empty() && r.arguments[0] == r.reproduce.value("assembly", ""),
          "a record accepted whose arguments run another car");
  // No word rerun passes on may choose where or whether to write: those are rerun's own options.
  for (const std::string& a : r.arguments)
    require(a != "--out" && a != "--force" && a != "--replace" && a != "--quiet" && a.rfind("--out=", 0) != 0 && a != "--",
            "a record accepted with an argument that decides where or whether to write");
}

}  // namespace railcar::fuzz
