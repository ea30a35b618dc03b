// libFuzzer target: geardyn::urdf::loadString on arbitrary bytes, then, for a model that
// loads, rnea at rest and in motion (checks.hpp). geardyn::urdf::Error is the documented
// refusal; a crash, sanitizer report, leak, hang, Finding or other exception is a finding.
// urdfdom and TinyXML2 are Debian's builds, not instrumented: memory errors inside them
// show only where they touch instrumented memory, and they add no coverage feedback.
#include "checks.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  geardyn::fuzz::checkUrdf(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
