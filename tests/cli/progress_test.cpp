// Progress lines when stderr is not a terminal (core/output/progress.hpp): one at
// every 10 % and at least one a minute, so that a log of a long run shows it
// is alive. The clock is the test's, so no test waits a minute.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "core/output/progress.hpp"

namespace railcar {
namespace {

using namespace std::chrono_literals;

struct Captured {
  std::FILE* f = std::tmpfile();
  ~Captured() { std::fclose(f); }
  std::string text() const {
    std::fflush(f);
    std::rewind(f);
    std::string s;
    for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
    return s;
  }
  int lines() const {
    const std::string s = text();
    return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
  }
};

TEST(Progress, LinesAtEveryTenPercentAndAtLeastOnceAMinute) {
  auto now = std::chrono::steady_clock::time_point{};
  Captured out;
  Progress p("run", Progress::Mode::lines, [&] { return now; }, out.f);
  p.set_simulated_time(1e4);
  now += 30s;
  p.update(0.01);  // neither a 10 % step nor a minute since the start
  EXPECT_EQ(out.lines(), 0) << out.text();
  now += 31s;
  p.update(0.02);  // 61 s since the start: a line although no 10 % step is reached
  ASSERT_EQ(out.lines(), 1) << out.text();
  EXPECT_NE(out.text().find("railcar run:   2% done (t = 200 of 1e+04 s), 61.0 s elapsed"), std::string::npos)
      << out.text();
  now += 59s;
  p.update(0.03);  // 59 s since that line: nothing
  EXPECT_EQ(out.lines(), 1) << out.text();
  now += 1s;
  p.update(0.04);  // a minute since the last line
  EXPECT_EQ(out.lines(), 2) << out.text();
  now += 1s;
  p.update(0.10);  // the first 10 % step, whatever the time
  EXPECT_EQ(out.lines(), 3) << out.text();
  EXPECT_NE(out.text().find(" 10% done"), std::string::npos) << out.text();
}

TEST(Progress, NoneWritesNothing) {
  auto now = std::chrono::steady_clock::time_point{};
  Captured out;
  Progress p("sweep", Progress::Mode::none, [&] { return now; }, out.f);
  now += 3600s;
  p.update(0.5);
  p.update(1.0);
  p.finish();
  EXPECT_EQ(out.text(), "");
}

}  // namespace
}  // namespace railcar
