// The CSV dialect of the `geardyn` tool (src/cli/csv.hpp): reading (whole, and row by
// row with Reader), number parsing, quoting, and every error message.
#include "csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using geardyn::cli::csv::appendQuoted;
using geardyn::cli::csv::Error;
using geardyn::cli::csv::parseNumber;
using geardyn::cli::csv::quote;
using geardyn::cli::csv::read;
using geardyn::cli::csv::Reader;
using geardyn::cli::csv::Row;
using geardyn::cli::csv::Table;
using Strings = std::vector<std::string>;

Table readText(const std::string& text) {
  std::istringstream in(text);
  return read(in, "states.csv");
}

/// The message of the csv::Error that reading `text` throws ("" if none).
std::string readError(const std::string& text) {
  try {
    readText(text);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

/// The message of the std::invalid_argument that parseNumber(text) throws ("" if none).
std::string numberError(const std::string& text) {
  try {
    parseNumber(text);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(CsvRead, HeaderAndRowsWithTheirLineNumbers) {
  const Table table = readText("t,q:a\n0,1.5\n0.1,-2\n");
  EXPECT_EQ(table.source, "states.csv");
  EXPECT_EQ(table.header, (Strings{"t", "q:a"}));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0].line, 2);
  EXPECT_EQ(table.rows[0].fields, (Strings{"0", "1.5"}));
  EXPECT_EQ(table.rows[1].line, 3);
  EXPECT_EQ(table.rows[1].fields, (Strings{"0.1", "-2"}));
}

TEST(CsvRead, CrlfAndNoFinalNewlineGiveTheSameTable) {
  const Table lf = readText("a,b\n1,2\n3,4\n");
  for (const char* text : {"a,b\r\n1,2\r\n3,4\r\n", "a,b\n1,2\n3,4", "a,b\r\n1,2\r\n3,4"}) {
    const Table other = readText(text);
    EXPECT_EQ(other.header, lf.header) << text;
    ASSERT_EQ(other.rows.size(), 2u) << text;
    EXPECT_EQ(other.rows[0].fields, lf.rows[0].fields) << text;
    EXPECT_EQ(other.rows[1].fields, lf.rows[1].fields) << text;
  }
}

TEST(CsvRead, SkipsBlankLinesButCountsThem) {
  const Table table = readText("\n  \na,b\n\n1,2\r\n \t\n3,4\n\n\n");
  EXPECT_EQ(table.header, (Strings{"a", "b"}));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0].line, 5);
  EXPECT_EQ(table.rows[1].line, 7);
}

TEST(CsvRead, SkipsAByteOrderMark) {
  EXPECT_EQ(readText("\xEF\xBB\xBFt,q:a\n0,1\n").header, (Strings{"t", "q:a"}));
}

TEST(CsvRead, DropsBlanksAroundFields) {
  const Table table = readText(" a ,\tb\t, c\n 1 ,2\t,\t3 \n");
  EXPECT_EQ(table.header, (Strings{"a", "b", "c"}));
  EXPECT_EQ(table.rows[0].fields, (Strings{"1", "2", "3"}));
}

TEST(CsvRead, EmptyFields) {
  const Table table = readText(",a,b\n0,,\n");
  EXPECT_EQ(table.header, (Strings{"", "a", "b"}));  // pandas writes an unnamed index column
  EXPECT_EQ(table.rows[0].fields, (Strings{"0", "", ""}));
}

TEST(CsvRead, QuotedFields) {
  const Table table = readText("\"t\", \"q:a,b\" ,\"say \"\"hi\"\"\"\n\" 1 \",\"\",2\n");
  EXPECT_EQ(table.header, (Strings{"t", "q:a,b", "say \"hi\""}));
  EXPECT_EQ(table.rows[0].fields, (Strings{" 1 ", "", "2"}));
}

TEST(CsvRead, HeaderOnlyHasNoRows) {
  const Table table = readText("t,q:a\n");
  EXPECT_EQ(table.header, (Strings{"t", "q:a"}));
  EXPECT_TRUE(table.rows.empty());
}

TEST(CsvRead, EmptyDocument) {
  for (const char* text : {"", "\n", "\r\n", " \n\t\n", "\xEF\xBB\xBF"}) {
    EXPECT_EQ(readError(text), "states.csv: empty file, expected a header row") << text;
  }
}

TEST(CsvRead, DuplicatedColumn) {
  EXPECT_EQ(readError("\nt,q:a,dq:a,q:a\n"), "states.csv:2: column 'q:a' appears twice (columns 2 and 4)");
  EXPECT_EQ(readError("a,\"a\"\n"), "states.csv:1: column 'a' appears twice (columns 1 and 2)");
}

TEST(CsvRead, RowWithTooFewOrTooManyFields) {
  EXPECT_EQ(readError("a,b,c\n1,2,3\n1,2\n"), "states.csv:3: too few fields (2, the header has 3)");
  EXPECT_EQ(readError("a,b,c\r\n1,2,3,\r\n"), "states.csv:2: too many fields (4, the header has 3)");
}

TEST(CsvRead, BadQuotes) {
  EXPECT_EQ(readError("a,\"b\n"), "states.csv:1: field 2: the quote is not closed on this line");
  EXPECT_EQ(readError("a,b\n1,\"2\"\"\n"), "states.csv:2: field 2: the quote is not closed on this line");
  EXPECT_EQ(readError("a,b\n\"1\"x,2\n"), "states.csv:2: field 1: text after the closing quote");
  EXPECT_EQ(readError("a,b\n1,2\"\n"), "states.csv:2: field 2: a quote inside an unquoted field");
}

TEST(CsvRead, StreamErrorIsReported) {
  std::istringstream in("a\n1\n");
  in.setstate(std::ios::badbit);
  try {
    read(in, "states.csv");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "states.csv: read error");
  }
}

TEST(CsvReader, RowByRowAsReadGivesThem) {
  const std::string text = "\xEF\xBB\xBF\n t , \"q:a\"\r\n0,1.5\n\n0.1,-2\n \n0.2,\" 3 \"";
  const Table table = readText(text);
  std::istringstream in(text);
  Reader reader(in, "states.csv");
  EXPECT_EQ(reader.source(), "states.csv");
  EXPECT_EQ(reader.header(), table.header);
  Row row;
  for (const Row& expected : table.rows) {
    ASSERT_TRUE(reader.next(row));
    EXPECT_EQ(row.line, expected.line);
    EXPECT_EQ(row.fields, expected.fields);
  }
  EXPECT_FALSE(reader.next(row));
  EXPECT_FALSE(reader.next(row)) << "the end stays the end";
}

TEST(CsvReader, HeaderErrorsComeFromTheConstructor) {
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {" \n", "states.csv: empty file, expected a header row"},
           {"a,a\n1,2\n", "states.csv:1: column 'a' appears twice (columns 1 and 2)"},
           {"a,\"b\n1,2\n", "states.csv:1: field 2: the quote is not closed on this line"}}) {
    std::istringstream in(text);
    try {
      Reader reader(in, "states.csv");
      ADD_FAILURE() << "no error: " << text;
    } catch (const Error& error) {
      EXPECT_EQ(error.what(), message);
    }
  }
}

TEST(CsvReader, AnErrorInARowComesAfterTheRowsBeforeIt) {
  std::istringstream in("a,b\n1,2\n3,4\n5\n7,8\n");
  Reader reader(in, "states.csv");
  Row row;
  ASSERT_TRUE(reader.next(row));
  EXPECT_EQ(row.fields, (Strings{"1", "2"}));
  ASSERT_TRUE(reader.next(row));
  EXPECT_EQ(row.fields, (Strings{"3", "4"}));
  try {
    reader.next(row);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "states.csv:4: too few fields (1, the header has 2)");
  }
}

TEST(CsvReader, FindColumnAndNumber) {
  std::istringstream in("t,q:elbow\n\n0,1.25\n0.1,abc\n");
  Reader reader(in, "states.csv");
  EXPECT_EQ(reader.find("q:elbow"), 1u);
  EXPECT_EQ(reader.find("q:b"), std::nullopt);
  EXPECT_EQ(reader.column("t"), 0u);
  EXPECT_THROW(reader.column("dq:elbow"), Error);
  Row row;
  ASSERT_TRUE(reader.next(row));
  EXPECT_EQ(reader.number(row, 1), 1.25);
  ASSERT_TRUE(reader.next(row));
  try {
    reader.number(row, 1);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "states.csv:4: column 'q:elbow' (2): 'abc' is not a number");
  }
}

TEST(CsvReader, StreamErrorIsReported) {
  std::istringstream in("a\n1\n");
  Reader reader(in, "states.csv");
  in.setstate(std::ios::badbit);
  Row row;
  try {
    reader.next(row);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "states.csv: read error");
  }
}

TEST(CsvTable, FindAndColumn) {
  const Table table = readText("t,q:a\n");
  EXPECT_EQ(table.find("q:a"), 1u);
  EXPECT_EQ(table.find("q:b"), std::nullopt);
  EXPECT_EQ(table.column("t"), 0u);
  try {
    table.column("dq:a");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "states.csv: no column 'dq:a'");
  }
}

TEST(CsvTable, NumberNamesLineAndColumn) {
  const Table table = readText("t,q:elbow\n\n0,1.25\n0.1,abc\n");
  EXPECT_EQ(table.number(table.rows[0], 1), 1.25);
  try {
    table.number(table.rows[1], 1);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "states.csv:4: column 'q:elbow' (2): 'abc' is not a number");
  }
}

TEST(CsvNumber, AcceptsStrtodSyntax) {
  EXPECT_EQ(parseNumber("0"), 0.0);
  EXPECT_EQ(parseNumber("-1.5"), -1.5);
  EXPECT_EQ(parseNumber("+2"), 2.0);
  EXPECT_EQ(parseNumber(".5"), 0.5);
  EXPECT_EQ(parseNumber("5."), 5.0);
  EXPECT_EQ(parseNumber("1e-3"), 1e-3);
  EXPECT_EQ(parseNumber("-2.5E+2"), -250.0);
  EXPECT_EQ(parseNumber("0x1p-2"), 0.25);
  EXPECT_TRUE(std::signbit(parseNumber("-0")));
  EXPECT_EQ(parseNumber("1e-320"), 1e-320);  // subnormal: finite, kept
  EXPECT_EQ(parseNumber("1.7976931348623157e308"), std::numeric_limits<double>::max());
}

TEST(CsvNumber, SeventeenDigitsReadBackExactly) {
  for (const double value : {0.1, 1.0 / 3.0, -123.456e-7, 5e-324, std::numeric_limits<double>::max()}) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    EXPECT_EQ(parseNumber(text), value) << text;
  }
}

TEST(CsvNumber, RefusesAnythingElse) {
  EXPECT_EQ(numberError("abc"), "'abc' is not a number");
  EXPECT_EQ(numberError("1.5x"), "'1.5x' is not a number");
  EXPECT_EQ(numberError(""), "'' is not a number");
  EXPECT_EQ(numberError(" 1"), "' 1' is not a number");
  EXPECT_EQ(numberError("1 "), "'1 ' is not a number");
  EXPECT_EQ(numberError("1,5"), "'1,5' is not a number");
  EXPECT_EQ(numberError("--1"), "'--1' is not a number");
  EXPECT_THROW(parseNumber(std::string("1\0", 2)), std::invalid_argument);
}

TEST(CsvNumber, RefusesNonFinite) {
  for (const char* text : {"nan", "NaN", "-nan", "inf", "-Infinity", "1e999", "-1e400"}) {
    EXPECT_EQ(numberError(text), "'" + std::string(text) + "' is not a finite number");
  }
}

TEST(CsvQuote, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(quote("tau:elbow"), "tau:elbow");
  EXPECT_EQ(quote(""), "");
  EXPECT_EQ(quote("0.25"), "0.25");
  EXPECT_EQ(quote("a,b"), "\"a,b\"");
  EXPECT_EQ(quote("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(quote(" a"), "\" a\"");
  EXPECT_EQ(quote("a\t"), "\"a\t\"");
  EXPECT_EQ(quote("a\rb"), "\"a\rb\"");
}

TEST(CsvQuote, AppendQuotedAppendsWhatQuoteGives) {
  std::string line = "x,";
  appendQuoted(line, "a,b");
  line += ',';
  appendQuoted(line, "plain");
  EXPECT_EQ(line, "x,\"a,b\",plain");
}

TEST(CsvQuote, ReadGivesQuotedFieldsBack) {
  const Strings fields{"plain", "a,b", "\"", " lead", "trail ", "", "x\"y\"\"z"};
  std::string line;
  for (const std::string& field : fields) line += (line.empty() ? "" : ",") + quote(field);
  const Table table = readText(line + "\n" + line + "\n");
  EXPECT_EQ(table.header, fields);
  EXPECT_EQ(table.rows.at(0).fields, fields);
}

}  // namespace
