// What the parts of the URDF loader share: the collector of errors and warnings, strict
// number parsing, the names of elements, and "did you mean".
#pragma once

#include "geardyn/urdf.hpp"

#include <tinyxml2.h>

#include <Eigen/Core>

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace geardyn::urdf::detail {

/// Errors and warnings of one document, reported in the order of their lines (those of the
/// whole document last). Strict: warnings are errors.
/// After max_errors errors, further ones are only counted.
class Diagnostics {
 public:
  Diagnostics(std::string source, const LoadOptions& options)
      : source_(std::move(source)), strict_(options.strict), max_errors_(std::max(1, options.max_errors)) {}

  const std::string& source() const { return source_; }

  void error(int line, const std::string& message) {
    if (static_cast<int>(errors_.size()) < max_errors_) {
      errors_.push_back({source_, line, message});
    } else {
      ++unreported_;
    }
  }
  void error(const tinyxml2::XMLElement& where, const std::string& message) { error(where.GetLineNum(), message); }

  void warning(int line, const std::string& message) {
    if (strict_) {
      error(line, message + " (an error with strict loading)");
    } else {
      warnings_.push_back({source_, line, message});
    }
  }
  void warning(const tinyxml2::XMLElement& where, const std::string& message) { warning(where.GetLineNum(), message); }

  bool hasErrors() const { return !errors_.empty(); }

  /// Throws Error with every error so far, if there is one.
  void throwIfErrors() const {
    if (errors_.empty()) return;
    std::vector<Diagnostic> errors = inLineOrder(errors_);
    if (unreported_ > 0) {
      errors.push_back({source_, 0, "... and " + std::to_string(unreported_) + " more error" +
                                        (unreported_ == 1 ? "" : "s")});
    }
    throw Error(std::move(errors));
  }

  /// The warnings, in the order of their lines.
  std::vector<Diagnostic> warnings() const { return inLineOrder(warnings_); }

 private:
  // By line; those of the whole document (line 0) last.
  static std::vector<Diagnostic> inLineOrder(std::vector<Diagnostic> found) {
    const auto key = [](const Diagnostic& d) { return d.line > 0 ? d.line : std::numeric_limits<int>::max(); };
    std::stable_sort(found.begin(), found.end(), [&](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
    return found;
  }

  std::string source_;
  bool strict_;
  int max_errors_;
  int unreported_ = 0;
  std::vector<Diagnostic> errors_;
  std::vector<Diagnostic> warnings_;
};

/// A number written in an attribute or element text, parsed strictly: the whole text (but
/// surrounding white space) is one finite decimal number.
std::optional<double> parseNumber(const char* text);

/// `count` numbers separated by white space ("x y z" for count 3).
std::optional<Eigen::VectorXd> parseNumbers(const char* text, int count);

/// The attribute `name` of `element` as `count` numbers, if it is there; if they do not
/// parse, an error "<owner>: <tag> attribute name='value' is not a number" (or "is not
/// three numbers") and nothing.
std::optional<Eigen::VectorXd> attributeNumbers(const tinyxml2::XMLElement& element, const char* name, int count,
                                                const std::string& owner, Diagnostics& diagnostics);
/// attributeNumbers for one number.
std::optional<double> attributeNumber(const tinyxml2::XMLElement& element, const char* name, const std::string& owner,
                                      Diagnostics& diagnostics);

/// The attribute's value, or "" when it is absent.
inline std::string attribute(const tinyxml2::XMLElement& element, const char* name) {
  const char* value = element.Attribute(name);
  return value ? value : "";
}

/// `<name>` of an element, for messages.
inline std::string tag(const tinyxml2::XMLElement& element) { return "<" + std::string(element.Name()) + ">"; }

/// The known name closest to `name` (at most two edits away, a transposition being one
/// edit), or "" when none is that close.
std::string closestName(const std::string& name, const std::vector<std::string>& known);

/// " (did you mean 'x'?)" for the known name closest to `name`, or "".
std::string didYouMean(const std::string& name, const std::vector<std::string>& known);

}  // namespace geardyn::urdf::detail
