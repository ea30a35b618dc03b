/// @file
/// The CSV dialect of the `geardyn` tool (docs/cli.md): reading a document with a header
/// row, row by row (Reader) or whole (read), strict number parsing, and quoting a field for
/// output. Kept apart from the commands so
/// that it can be unit-tested and fuzzed on its own.
///
/// The dialect: fields separated by commas, one record per line; LF or CRLF line endings,
/// the last line with or without its newline; a UTF-8 byte order mark at the start is
/// skipped; blank (empty or whitespace-only) lines are skipped; spaces and tabs around a
/// field are dropped; a field may be quoted ("a, b", with "" for a quote), but not across
/// lines. The first non-blank line is the header: column names, each at most once. Every
/// other line is a row with exactly one field per column.
#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace geardyn::cli::csv {

/// A malformed document or cell. The message starts with the document's name and, when
/// the problem is on one line, its number: "STATES.csv:5: ...".
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One data row and the line it was read from (1-based, counting every physical line).
struct Row {
  int line = 0;
  std::vector<std::string> fields;
};

/// Reads a document row by row, holding one line at a time: the memory it needs does not
/// grow with the number of rows. The constructor reads the header.
class Reader {
 public:
  /// Reads up to and including the header from `in`, which must outlive the reader.
  /// `source` names the document in messages.
  /// @throws Error for an empty document (no header), a duplicated column name, a bad
  /// quoted field in the header; or if the stream fails.
  Reader(std::istream& in, std::string source);

  /// The document's name, for messages.
  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }

  /// Index of the column with this name, if there is one.
  std::optional<std::size_t> find(const std::string& name) const;
  /// Index of the column with this name; throws Error "<source>: no column '<name>'".
  std::size_t column(const std::string& name) const;
  /// The cell of `row` in `column` as a number (parseNumber); throws Error
  /// "<source>:<line>: column '<name>' (<1-based index>): <reason>".
  double number(const Row& row, std::size_t column) const;

  /// Reads the next data row into `row`, reusing its storage (a loop over one Row
  /// allocates nothing once its strings are long enough); false at the end of the
  /// document, `row` then unspecified.
  /// @throws Error for a row with too few or too many fields, a bad quoted field; or if
  /// the stream fails.
  bool next(Row& row);

 private:
  /// The next non-blank line into line_ (without its line ending); false at the end.
  bool nextLine();

  std::istream& in_;
  std::string source_;
  std::vector<std::string> header_;
  std::string line_;
  int line_number_ = 0;
};

/// A whole document read by read(): every row has header.size() fields.
struct Table {
  /// The document's name, for messages.
  std::string source;
  std::vector<std::string> header;
  std::vector<Row> rows;

  /// As Reader::find.
  std::optional<std::size_t> find(const std::string& name) const;
  /// As Reader::column.
  std::size_t column(const std::string& name) const;
  /// As Reader::number.
  double number(const Row& row, std::size_t column) const;
};

/// Reads a whole document with a Reader. `source` names it in messages.
/// @throws Error as Reader and Reader::next.
Table read(std::istream& in, const std::string& source);

/// The whole of `text` read as one finite number in std::strtod's syntax (decimal or
/// hexadecimal, optional sign and exponent; the "C" locale's decimal point), with nothing
/// before or after it: "1.5x", "", " 1", "nan", "inf" and overflowing values like "1e999"
/// are refused.
/// @throws std::invalid_argument "'<text>' is not a number" or "'<text>' is not a finite number".
double parseNumber(const std::string& text);

/// `field` for writing into a row of a document in this dialect: unchanged, or, if it holds
/// a comma, a quote or a line break or starts or ends with a space or tab, quoted (with
/// its quotes doubled) as RFC 4180 says. read() gives it back, except a field with a line
/// break: read() takes each line as one record.
std::string quote(const std::string& field);

/// Appends quote(field) to `line`, without a temporary string.
void appendQuoted(std::string& line, const std::string& field);

}  // namespace geardyn::cli::csv
