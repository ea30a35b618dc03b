#include "diagnostics.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace geardyn::urdf::detail {

std::optional<double> parseNumber(const char* text) {
  if (!text) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text, &end);
  if (end == text || errno == ERANGE || !std::isfinite(value)) return std::nullopt;
  while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r') ++end;
  if (*end != '\0') return std::nullopt;
  return value;
}

std::optional<Eigen::VectorXd> parseNumbers(const char* text, int count) {
  if (!text) return std::nullopt;
  std::istringstream stream(text);
  std::string word;
  std::vector<double> values;
  while (stream >> word) {
    const auto value = parseNumber(word.c_str());
    if (!value) return std::nullopt;
    values.push_back(*value);
  }
  if (static_cast<int>(values.size()) != count) return std::nullopt;
  return Eigen::Map<const Eigen::VectorXd>(values.data(), count);
}

std::optional<Eigen::VectorXd> attributeNumbers(const tinyxml2::XMLElement& element, const char* name, int count,
                                                const std::string& owner, Diagnostics& diagnostics) {
  const char* value = element.Attribute(name);
  if (!value) return std::nullopt;
  const auto parsed = parseNumbers(value, count);
  if (!parsed) {
    static const char* const kCounts[] = {"", "a number", "two numbers", "three numbers"};
    diagnostics.error(element, owner + ": " + tag(element) + " attribute " + name + "='" + value + "' is not " +
                                   (count <= 3 ? kCounts[count] : std::to_string(count) + " numbers"));
  }
  return parsed;
}

std::optional<double> attributeNumber(const tinyxml2::XMLElement& element, const char* name, const std::string& owner,
                                      Diagnostics& diagnostics) {
  const auto parsed = attributeNumbers(element, name, 1, owner, diagnostics);
  return parsed ? std::optional<double>((*parsed)[0]) : std::nullopt;
}

namespace {

// Optimal string alignment distance: insertions, deletions, substitutions and
// transpositions of neighbours, each one edit.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::string closestName(const std::string& name, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = 3;
  for (const std::string& candidate : known) {
    const std::size_t distance = editDistance(name, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string didYouMean(const std::string& name, const std::vector<std::string>& known) {
  const std::string closest = closestName(name, known);
  return closest.empty() ? "" : " (did you mean '" + closest + "'?)";
}

}  // namespace geardyn::urdf::detail
