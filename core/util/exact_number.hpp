// Exact-number text: every double railcar writes for a program to read back
// (CSV files, gnuplot data, JSON, command lines in run records, messages about
// exact bounds) is written by exact_number and read by read_exact_number, so
// a value written reads back as the same double, bit for bit.
//
// The forms differ only where their readers differ; each output file keeps
// the form it has always had (docs/cli.md):
//   csv       %.17g, NaN as "nan" (never "-nan"), "inf", "-inf": history.csv,
//             ymax.csv, sweep.csv, sweep-stats.csv, psd.csv;
//   gnuplot   %.17g, every non-finite value as "NaN" (the plot scripts'
//             `set datafile missing 'NaN'`): the figures' data files;
//   shortest  the shortest text that reads back (std::to_chars), "nan",
//             "inf", "-inf": option values in run records, messages;
//   json      nlohmann-json's number text (shortest digits, "7.0" for a whole
//             number, "1e-05"), null for NaN and infinities, which JSON
//             cannot write: summary.json and every JSON file.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace railcar {

enum class NumberForm { csv, gnuplot, shortest, json };

std::string exact_number(double v, NumberForm form = NumberForm::csv);

/// The room write_csv_number needs at out: the longest text of the csv form,
/// "-1.2345678901234567e-308", is 24 characters, and the writer copies its
/// digits in fixed lengths, up to 35 characters from out.
inline constexpr int kCsvNumberChars = 48;

/// exact_number(v, NumberForm::csv)'s text written at out (room for
/// kCsvNumberChars characters, no terminating NUL): a pointer past its end;
/// what lies beyond it within that room is scratch.
/// For writers of many numbers (history.csv's rows), without a string each.
char* write_csv_number(char* out, double v);

/// The number a whole text spells (strtod's grammar, so every form above but
/// JSON's null: "0.1", "1e-05", "nan", "NaN", "inf"); nullopt if the text is
/// empty or anything follows the number. Callers that need a finite value check it.
std::optional<double> read_exact_number(std::string_view text);

}  // namespace railcar
