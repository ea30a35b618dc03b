// libFuzzer target: the `geardyn` tool's CSV reader (src/cli/csv.hpp) on arbitrary bytes:
// read(), every cell through Table::number(), column lookups and the quote() round trip
// (checks.hpp). geardyn::cli::csv::Error is the documented refusal; a crash, sanitizer
// report, leak, hang, Finding or other exception is a finding.
#include "checks.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  geardyn::fuzz::checkCsv(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
