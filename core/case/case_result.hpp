// One case's result as one document (issue 24, "one result schema"): made
// once, when the case ends (run_case, unrun_case: CaseRun::result), with
// nlohmann-json, and read by every view of the result:
//   - summary.json (summary_document laid out by summary_json);
//   - the Python run result (python/src/run.cpp: summary_document as a dict);
//   - the value columns of a sweep row, sweep.csv and sweep-stats.csv (case_columns);
//   - the printed report of `railcar run` (cli/run_command.cpp).
// A field added here reaches all of them; docs/cli.md ("summary.json") lists them.
#pragma once

#include <string>
#include <vector>

#include "core/case/case_run.hpp"
#include "core/output/json_text.hpp"

namespace railcar {

/// The document of a finished (or unrun) case: status, reason, steps, t_end,
/// wall_seconds, results, metrics (metrics_document), aar, aar_carbodies and
/// ride, in summary.json's order. Doubles are stored as they are, NaN included:
/// the JSON text writes a non-finite one as null, the Python view keeps nan.
Json case_result(const CaseRun& c);

/// summary.json's document: file, reproduce (if not null; core/case/run_record.hpp),
/// conditions (speed, dt, duration, numerics, track, kernel), then c.result's members.
Json summary_document(const AssemblySpec& spec, const std::string& kernel, const CaseRun& c,
                      const Json& reproduce = nullptr);

/// summary.json's text of a summary_document: one member per line, the small
/// objects on their line (json_inline), metrics one member per line
/// (json_lines), the ride one point per line.
std::string summary_json(const Json& summary);

/// summary.json of one case: summary_json(summary_document(...)).
std::string summary_json(const AssemblySpec& spec, const std::string& kernel, const CaseRun& c,
                         const Json& reproduce = nullptr);

/// What sweep.csv has of a case after its speed and status, from c.result:
/// steps, t_end_s, the results, the flat metrics of the first set
/// ("metrics.NAME"), aar_pass (1 or 0); then, appended, the metrics added since
/// (added_metrics_with_units), each carbody's AAR verdict
/// ("aar_carbodies.BODY.pass", 1 or 0) and each ride point's indices
/// ("ride.BODY.POINT.sperling_wz_vertical", ..._lateral,
/// "iso2631_aw_vertical_m_s2", ..._lateral_m_s2).
Scalars case_columns(const CaseRun& c);

/// sweep.csv's headers of case_columns(c), "NAME [UNIT]" (core/output/csv_header.hpp),
/// the units from the results' and metrics' definitions.
std::vector<std::string> case_column_headers(const CaseRun& c);

}  // namespace railcar
