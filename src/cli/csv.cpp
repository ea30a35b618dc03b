#include "csv.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <utility>

namespace geardyn::cli::csv {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

std::size_t skipBlanks(const std::string& text, std::size_t pos) {
  while (pos < text.size() && isBlank(text[pos])) ++pos;
  return pos;
}

bool isBlankLine(const std::string& line) { return skipBlanks(line, 0) == line.size(); }

/// "source:line", for messages.
std::string where(const std::string& source, int line) { return source + ":" + std::to_string(line); }

/// Splits one line into `fields`, reusing their storage. `source` and `line_number` name
/// the line in messages.
void splitLine(const std::string& line, const std::string& source, int line_number, std::vector<std::string>& fields) {
  const auto fail = [&](std::size_t field, const char* problem) {
    throw Error(where(source, line_number) + ": field " + std::to_string(field + 1) + ": " + problem);
  };
  std::size_t count = 0;
  std::size_t pos = 0;
  while (true) {
    if (count == fields.size()) fields.emplace_back();
    std::string& field = fields[count];
    field.clear();
    pos = skipBlanks(line, pos);
    if (pos < line.size() && line[pos] == '"') {
      for (++pos;; ++pos) {
        if (pos == line.size()) fail(count, "the quote is not closed on this line");
        if (line[pos] == '"') {
          if (pos + 1 == line.size() || line[pos + 1] != '"') break;
          ++pos;  // "" is one quote
        }
        field += line[pos];
      }
      pos = skipBlanks(line, pos + 1);
      if (pos < line.size() && line[pos] != ',') fail(count, "text after the closing quote");
    } else {
      const std::size_t end = std::min(line.find(',', pos), line.size());
      std::size_t last = end;
      while (last > pos && isBlank(line[last - 1])) --last;
      field.assign(line, pos, last - pos);
      if (field.find('"') != std::string::npos) fail(count, "a quote inside an unquoted field");
      pos = end;
    }
    ++count;
    if (pos == line.size()) break;
    ++pos;  // the comma
  }
  fields.resize(count);
}

std::optional<std::size_t> findIn(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  return std::nullopt;
}

std::size_t columnIn(const std::vector<std::string>& header, const std::string& source, const std::string& name) {
  if (const std::optional<std::size_t> index = findIn(header, name)) return *index;
  throw Error(source + ": no column '" + name + "'");
}

double numberIn(const std::vector<std::string>& header, const std::string& source, const Row& row,
                std::size_t column) {
  try {
    return parseNumber(row.fields.at(column));
  } catch (const std::invalid_argument& error) {
    throw Error(where(source, row.line) + ": column '" + header.at(column) + "' (" + std::to_string(column + 1) +
                "): " + error.what());
  }
}

}  // namespace

Reader::Reader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {
  if (!nextLine()) throw Error(source_ + ": empty file, expected a header row");
  splitLine(line_, source_, line_number_, header_);
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < header_.size(); ++i) {
    const auto [previous, inserted] = seen.emplace(header_[i], i);
    if (!inserted) {
      throw Error(where(source_, line_number_) + ": column '" + header_[i] + "' appears twice (columns " +
                  std::to_string(previous->second + 1) + " and " + std::to_string(i + 1) + ")");
    }
  }
}

bool Reader::nextLine() {
  while (std::getline(in_, line_)) {
    ++line_number_;
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    if (line_number_ == 1 && line_.compare(0, 3, "\xEF\xBB\xBF") == 0) line_.erase(0, 3);
    if (!isBlankLine(line_)) return true;
  }
  if (in_.bad()) throw Error(source_ + ": read error");
  return false;
}

bool Reader::next(Row& row) {
  if (!nextLine()) return false;
  row.line = line_number_;
  splitLine(line_, source_, line_number_, row.fields);
  if (row.fields.size() != header_.size()) {
    throw Error(where(source_, line_number_) + ": too " + (row.fields.size() < header_.size() ? "few" : "many") +
                " fields (" + std::to_string(row.fields.size()) + ", the header has " +
                std::to_string(header_.size()) + ")");
  }
  return true;
}

std::optional<std::size_t> Reader::find(const std::string& name) const { return findIn(header_, name); }

std::size_t Reader::column(const std::string& name) const { return columnIn(header_, source_, name); }

double Reader::number(const Row& row, std::size_t column) const { return numberIn(header_, source_, row, column); }

std::optional<std::size_t> Table::find(const std::string& name) const { return findIn(header, name); }

std::size_t Table::column(const std::string& name) const { return columnIn(header, source, name); }

double Table::number(const Row& row, std::size_t column) const { return numberIn(header, source, row, column); }

Table read(std::istream& in, const std::string& source) {
  Reader reader(in, source);
  Table table{reader.source(), reader.header(), {}};
  for (Row row; reader.next(row);) table.rows.push_back(std::move(row));
  return table;
}

double parseNumber(const std::string& text) {
  // strtod skips leading white space itself; refuse it, as trailing text is refused.
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) {
    throw std::invalid_argument("'" + text + "' is not a number");
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) throw std::invalid_argument("'" + text + "' is not a number");
  if (!std::isfinite(value)) throw std::invalid_argument("'" + text + "' is not a finite number");
  return value;
}

void appendQuoted(std::string& line, const std::string& field) {
  const bool plain = field.find_first_of(",\"\r\n") == std::string::npos &&
                     (field.empty() || (!isBlank(field.front()) && !isBlank(field.back())));
  if (plain) {
    line += field;
    return;
  }
  line += '"';
  for (const char c : field) {
    if (c == '"') line += '"';
    line += c;
  }
  line += '"';
}

std::string quote(const std::string& field) {
  std::string quoted;
  appendQuoted(quoted, field);
  return quoted;
}

}  // namespace geardyn::cli::csv
