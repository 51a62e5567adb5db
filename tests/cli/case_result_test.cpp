// One result document per case (core/case/case_result.hpp), in process: every
// view reads it. summary.json is its text, laid out as before (one member per
// line, metrics one per line, the ride one point per line); a sweep row's
// value columns are its values, the columns that were there first in their
// places and the new ones appended; exact numbers are one function pair
// (core/util/exact_number.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/case/case_result.hpp"
#include "core/studies/sweep_runner.hpp"
#include "core/util/exact_number.hpp"

namespace railcar {
namespace {

SweepOptions short_run() {
  SweepOptions o;
  o.c.file = RAILCAR_ASSEMBLIES_DIR "/listing_car.toml";
  o.c.duration = 0.2;
  o.c.settle_time_s = 0.1;
  o.c.kernel = "generic";  // no compiler here
  o.speeds = "7";
  return o;
}

/// The one case of short_run(), run.
CaseRun run_it(const SweepPlan& plan) {
  const SweepVariant& v = plan.variants().front();
  std::unique_ptr<RailInput> rail = make_case_rail(v.lc.spec, *v.lc.model, v.options.ramp_in);
  CaseIo io;
  io.metrics = &v.metrics;
  return run_case(v.lc.spec, *v.lc.model, *rail, io);
}

TEST(CaseResult, ColumnsAreTheDocumentsValuesTheNewOnesAppended) {
  const SweepPlan plan(short_run());
  const CaseRun c = run_it(plan);
  ASSERT_EQ(c.output.status, RunStatus::completed) << c.output.reason;
  const Json& doc = c.result;
  const Scalars cols = case_columns(c);
  // The row the sweep makes of this case is these columns.
  EXPECT_EQ(cols.size(), plan.value_columns().size());
  std::vector<std::string> names;
  for (const auto& [name, v] : cols) names.push_back(name);
  EXPECT_EQ(names, plan.value_columns());
  auto bits_equal = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b)); };
  size_t at = 0;
  EXPECT_EQ(cols[at++].second, doc["steps"].get<double>());
  EXPECT_EQ(cols[at++].second, doc["t_end"].get<double>());
  for (const auto& [k, v] : doc["results"].items()) {
    EXPECT_EQ(cols[at].first, k);
    EXPECT_TRUE(bits_equal(cols[at++].second, v.get<double>())) << k;
  }
  const size_t added = added_metrics_with_units(c.metrics).size();
  ASSERT_GT(added, 0u);
  std::vector<std::pair<std::string, double>> metrics;
  for (const auto& [k, v] : doc["metrics"].items())
    if (!v.is_string()) metrics.emplace_back("metrics." + k, v.get<double>());
  for (size_t i = 0; i + added < metrics.size(); ++i) {
    EXPECT_EQ(cols[at].first, metrics[i].first);
    EXPECT_TRUE(bits_equal(cols[at++].second, metrics[i].second)) << metrics[i].first;
  }
  EXPECT_EQ(cols[at].first, "aar_pass");  // the last of the columns sweep.csv had before
  EXPECT_EQ(cols[at++].second, doc["aar"]["pass"].get<bool>() ? 1.0 : 0.0);
  for (size_t i = metrics.size() - added; i < metrics.size(); ++i) {
    EXPECT_EQ(cols[at].first, metrics[i].first);
    EXPECT_TRUE(bits_equal(cols[at++].second, metrics[i].second)) << metrics[i].first;
  }
  ASSERT_EQ(doc["aar_carbodies"].size(), 1u);
  EXPECT_EQ(cols[at].first, "aar_carbodies.carbody.pass");
  EXPECT_EQ(cols[at++].second, doc["aar_carbodies"][0]["pass"].get<bool>() ? 1.0 : 0.0);
  ASSERT_GT(doc["ride"].size(), 0u);
  for (const Json& p : doc["ride"])
    for (const char* key : {"sperling_wz_vertical", "sperling_wz_lateral", "iso2631_aw_vertical_m_s2", "iso2631_aw_lateral_m_s2"}) {
      EXPECT_EQ(cols[at].first, "ride.carbody." + p["point"].get<std::string>() + "." + key);
      EXPECT_TRUE(std::isfinite(cols[at].second)) << cols[at].first;  // 0.1 s at 400 Hz: enough samples
      EXPECT_EQ(cols[at++].second, p[key].get<double>());
    }
  EXPECT_EQ(at, cols.size());
  const std::vector<std::string> headers = case_column_headers(c);
  EXPECT_EQ(headers[cols.size() - 1], "ride.carbody." + doc["ride"].back()["point"].get<std::string>() +
                                          ".iso2631_aw_lateral_m_s2 [m/s^2]");
}

TEST(CaseResult, SummaryJsonIsTheDocumentLaidOutOneMemberPerLine) {
  const SweepPlan plan(short_run());
  const SweepVariant& v = plan.variants().front();
  const CaseRun c = run_it(plan);
  const Json summary = summary_document(v.lc.spec, v.lc.kernel, c);
  const std::string text = summary_json(summary);
  // Parsed back, the document itself (null where it holds a non-finite double).
  const Json back = Json::parse(text);
  EXPECT_EQ(back.dump(), summary.dump());
  // The layout: the small objects on their line, metrics one member per line
  // with its closing brace at the start of a line, the ride one point per line.
  EXPECT_EQ(text.substr(0, 12), "{\n  \"file\": ");
  EXPECT_NE(text.find("\n  \"conditions\": {\"speed\": 7.0, \"dt\": "), std::string::npos) << text;
  EXPECT_NE(text.find("\n  \"metrics\": {\n  \"static_load_source\": "), std::string::npos);
  EXPECT_NE(text.find("\n}"), text.size() - 2);  // metrics' brace, besides the document's
  EXPECT_NE(text.find("\n  \"ride\": [\n    {\"body\": \"carbody\", \"point\": "), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 7), "\n  ]\n}\n");
  // The Python result's document is this one too (python/src/run.cpp); the
  // unrun case's NaN reach the text as null.
  const CaseRun none = unrun_case(*v.lc.model, v.metrics, RunStatus::interrupted, "not started");
  const std::string unrun = summary_json(v.lc.spec, v.lc.kernel, none);
  EXPECT_NE(unrun.find("\"carbody_roll_max_rad\": null"), std::string::npos) << unrun;
  EXPECT_TRUE(std::isnan(none.result["results"]["carbody_roll_max_rad"].get<double>()));
}

TEST(ExactNumber, EachFormReadsBackAndKeepsItsFilesSpelling) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(exact_number(0.1), "0.10000000000000001");  // %.17g: csv files
  EXPECT_EQ(exact_number(-nan), "nan");
  EXPECT_EQ(exact_number(-inf), "-inf");
  EXPECT_EQ(exact_number(0.1, NumberForm::gnuplot), "0.10000000000000001");
  EXPECT_EQ(exact_number(inf, NumberForm::gnuplot), "NaN");
  EXPECT_EQ(exact_number(0.1, NumberForm::shortest), "0.1");
  EXPECT_EQ(exact_number(1e5, NumberForm::shortest), "1e+05");
  EXPECT_EQ(exact_number(1e5, NumberForm::json), "100000.0");
  EXPECT_EQ(exact_number(nan, NumberForm::json), "null");
  for (double v : {0.1, 1.0 / 3.0, -0.0, 5e-324, 1.7976931348623157e308, 124589.9})
    for (NumberForm f : {NumberForm::csv, NumberForm::gnuplot, NumberForm::shortest, NumberForm::json}) {
      const std::optional<double> back = read_exact_number(exact_number(v, f));
      ASSERT_TRUE(back) << exact_number(v, f);
      EXPECT_EQ(*back, v);
      EXPECT_EQ(std::signbit(*back), std::signbit(v)) << exact_number(v, f);
    }
  EXPECT_TRUE(std::isnan(*read_exact_number("nan")));
  EXPECT_TRUE(std::isnan(*read_exact_number("NaN")));
  EXPECT_FALSE(read_exact_number(""));
  EXPECT_FALSE(read_exact_number("1.5x"));
  EXPECT_FALSE(read_exact_number("null"));
}

}  // namespace
}  // namespace railcar
