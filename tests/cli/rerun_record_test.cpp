// What rerun takes from a record (core/case/rerun_record.hpp), in process: the
// bounds checked before parsing (the size limit, which a CLI test would need a
// 64 MB file for, and the nesting depth outside strings), and the allow-list of
// recorded options on a record made by hand.
#include <gtest/gtest.h>

#include "core/util/exit_codes.hpp"
#include "core/case/rerun_record.hpp"

namespace railcar {
namespace {

std::string message(const std::string& text) {
  try {
    parse_rerun_record(text, "r/summary.json");
  } catch (const BadInput& e) {
    return e.what();
  }
  return "";
}

std::string record(const std::string& command, const std::string& arguments) {
  return R"({"reproduce":{"command":")" + command + R"(","arguments":[)" + arguments +
         R"(],"assembly":"car.toml","files":[{"path":"./car.toml","fnv1a64":"0"}]}})";
}

TEST(RerunRecord, TextBeyondTheSizeLimitIsRefusedUnparsed) {
  const std::string why = message(std::string(kMaxRecordBytes + 1, ' '));
  EXPECT_EQ(why.rfind("r/summary.json: " + std::to_string(kMaxRecordBytes + 1) + " bytes, more than a record's limit", 0), 0u)
      << why;
}

TEST(RerunRecord, NestingIsCountedOutsideStringsOnly) {
  EXPECT_EQ(json_nesting_depth(R"({"a":[{}, [1]]})", 64), 3);
  EXPECT_EQ(json_nesting_depth(R"(["[[[{{", "\"[[", "\\"])", 64), 1);
  EXPECT_EQ(json_nesting_depth(std::string(1000, '['), 64), 65);  // stops counting past the limit
  EXPECT_EQ(message(std::string(65, '[') + std::string(65, ']')),
            "r/summary.json: arrays and objects nested more than 64 deep (railcar writes a few levels: is it "
            "railcar's summary.json?)");
}

TEST(RerunRecord, OnlyRecordedOptionsOfItsCommandPass) {
  const RerunRecord r = parse_rerun_record(
      record("sweep", R"("car.toml","--speeds","6,8","--case-outputs","--set","a.b=-1","--ramp-in","-0","--jobs","2")"),
      "r/summary.json");
  EXPECT_EQ(r.command, "sweep");
  EXPECT_EQ(r.arguments.size(), 10u);
  EXPECT_EQ(message(record("run", R"("car.toml","--case-outputs")")),
            "r/summary.json: reproduce.arguments: '--case-outputs' is not an option railcar records for run (a record "
            "never says where or whether to write: rerun's --out and --replace do)");
  EXPECT_NE(message(record("sweep", R"("car.toml","--jobs","-j")")).find("'--jobs' needs its value next, got '-j'"),
            std::string::npos);
  EXPECT_NE(message(record("run", R"("--force","car.toml")")).find("expected the assembly file first, got '--force'"),
            std::string::npos);
  EXPECT_NE(message(record("plot", R"("car.toml")")).find("reproduce.command: expected run or sweep, got 'plot'"),
            std::string::npos);
  EXPECT_NE(message(record("run", R"("car.toml", 7)")).find("expected an array of strings"), std::string::npos);
  // No library loaded on a record's say: [plugins] is the car file's (hashed), however the path is quoted.
  for (const char* set : {R"("--set","plugins.load=[\"/tmp/x.so\"]")", R"("--set","\"plugins\".load=[]")",
                          R"("--set"," plugins .load=[]")", R"("--unset","plugins")", R"("--set","plu\"gins\".load=[]")"}) {
    SCOPED_TRACE(set);
    EXPECT_NE(message(record("run", std::string(R"("car.toml",)") + set)).find("a record may not change [plugins]"),
              std::string::npos);
  }
  EXPECT_EQ(message(record("run", R"("car.toml","--set","parameters.plugins=1","--set","\"plugins.x\"=1")")), "");
}

}  // namespace
}  // namespace railcar
