// The oracles of the fuzz targets (fuzz/urdf_fuzzer.cpp, fuzz/csv_fuzzer.cpp), shared with
// the replay test tests/fuzz_regression_test.cpp so that a regression input is judged the
// same way in the fuzzer and in the normal build.
//
// Each check takes one input and returns whether it was accepted. Refusing an input with
// the documented exception type (geardyn::urdf::Error, geardyn::cli::csv::Error) is fine;
// a broken promise of the documented behaviour throws Finding, which the fuzzers let
// escape (std::terminate: libFuzzer reports a crash) and the test reports as a failure.
// Anything else (another exception type, a crash, a sanitizer report) is a finding too.
#pragma once

#include "csv.hpp"

#include <geardyn/geardyn.hpp>
#include <geardyn/urdf.hpp>

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace geardyn::fuzz {

/// A documented promise the input broke (not one of the documented refusals).
class Finding : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

inline bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

/// loadString on `xml`, normal and strict. A model that loads must be usable: rnea at
/// rest (q = dq = ddq = 0, only gravity) and in motion (all ones) is finite in every rotor
/// model. Every error and warning must name the document, as include/geardyn/urdf.hpp
/// says; strict loading must succeed exactly when the normal load gave no warning.
inline bool checkUrdf(const std::string& xml) {
  const std::string source = "fuzz.urdf";
  const auto expectNamed = [&](const std::vector<urdf::Diagnostic>& found, const char* what) {
    for (const urdf::Diagnostic& diagnostic : found) {
      if (diagnostic.source != source || !startsWith(diagnostic.text(), source + ":")) {
        throw Finding(std::string(what) + " does not start with the document's name: " + diagnostic.text());
      }
    }
  };
  std::optional<Model<double>> model;
  urdf::LoadReport report;
  try {
    model.emplace(urdf::loadString(xml, source, {}, &report));
  } catch (const urdf::Error& error) {
    if (!startsWith(error.what(), source + ":") || error.diagnostics().empty()) {
      throw Finding(std::string("urdf::Error does not start with the document's name: ") + error.what());
    }
    expectNamed(error.diagnostics(), "an error");
    return false;
  }
  expectNamed(report.warnings, "a warning");
  urdf::LoadOptions strict;
  strict.strict = true;
  bool strict_loads = true;
  try {
    urdf::LoadReport strict_report;
    urdf::loadString(xml, source, strict, &strict_report);
  } catch (const urdf::Error&) {
    strict_loads = false;
  }
  if (strict_loads != report.warnings.empty()) {
    throw Finding(strict_loads ? "strict loading accepts a document that warns" : "strict loading refuses a document "
                                                                                   "that loads without a warning");
  }
  const int n = model->nv();
  Data<double> data(*model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n), one = Eigen::VectorXd::Ones(n);
  for (const RotorModel mode : {RotorModel::Complete, RotorModel::Approximate, RotorModel::Rigid}) {
    if (!rnea(*model, data, zero, zero, zero, mode).allFinite()) {
      throw Finding("a loaded model gives non-finite torques at rest (q = dq = ddq = 0)");
    }
    if (!rnea(*model, data, one, one, one, mode).allFinite()) {
      throw Finding("a loaded model gives non-finite torques at q = dq = ddq = 1");
    }
  }
  return true;
}

/// csv::read on `bytes`; for a table that reads: every row has one field per column and a
/// line number after the previous one; every cell is a finite number or a csv::Error
/// naming the source and line; every column is found by its name; and the table written
/// back with csv::quote reads back the same (after a blank first line, so that a header
/// field starting with a byte order mark is not taken for one; a single column with an
/// empty cell is left out: its line is blank, which read() skips, as documented).
inline bool checkCsv(const std::string& bytes) {
  namespace csv = geardyn::cli::csv;
  const std::string source = "fuzz.csv";
  std::optional<csv::Table> table;
  try {
    std::istringstream in(bytes);
    table.emplace(csv::read(in, source));
  } catch (const csv::Error& error) {
    if (!startsWith(error.what(), source + ":")) {
      throw Finding(std::string("csv::Error does not start with the document's name: ") + error.what());
    }
    return false;
  }
  if (table->header.empty()) throw Finding("a table without columns");
  int previous_line = 0;
  bool single_empty = false;
  for (const csv::Row& row : table->rows) {
    if (row.fields.size() != table->header.size()) throw Finding("a row with the wrong number of fields");
    if (row.line <= previous_line) throw Finding("row line numbers do not increase");
    previous_line = row.line;
    for (std::size_t column = 0; column < row.fields.size(); ++column) {
      try {
        if (!std::isfinite(table->number(row, column))) throw Finding("number() gave a non-finite value");
      } catch (const csv::Error& error) {
        if (!startsWith(error.what(), source + ":" + std::to_string(row.line) + ": column '")) {
          throw Finding(std::string("number(): the message does not name the line and column: ") + error.what());
        }
      }
    }
    if (row.fields.size() == 1 && row.fields[0].empty()) single_empty = true;
  }
  for (std::size_t column = 0; column < table->header.size(); ++column) {
    if (table->column(table->header[column]) != column) throw Finding("column() does not find a column by its name");
  }
  if (table->header.size() == 1 && table->header[0].empty()) single_empty = true;
  if (single_empty) return true;

  auto line = [](const std::vector<std::string>& fields) {
    std::string text;
    for (std::size_t i = 0; i < fields.size(); ++i) text += (i ? "," : "") + csv::quote(fields[i]);
    return text + "\n";
  };
  std::string written = "\n" + line(table->header);
  for (const csv::Row& row : table->rows) written += line(row.fields);
  std::istringstream again(written);
  csv::Table back;
  try {
    back = csv::read(again, source);
  } catch (const csv::Error& error) {
    throw Finding(std::string("the table written back with quote() does not read: ") + error.what());
  }
  if (back.header != table->header || back.rows.size() != table->rows.size()) {
    throw Finding("the table written back with quote() reads back different");
  }
  for (std::size_t i = 0; i < back.rows.size(); ++i) {
    if (back.rows[i].fields != table->rows[i].fields) throw Finding("a row written back with quote() reads back different");
  }
  return true;
}

}  // namespace geardyn::fuzz
