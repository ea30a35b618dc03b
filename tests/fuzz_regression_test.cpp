// Replays the fuzzing inputs through the normal build: every kept crash input
// (fuzz/regressions/{urdf,csv}/) and every seed (fuzz/corpus/{urdf,csv}/) must load or be
// refused with the documented error (geardyn::urdf::Error, geardyn::cli::csv::Error),
// judged by the fuzzers' own oracles (fuzz/checks.hpp): no other exception, and a loaded
// model gives finite torques. Under ASan/UBSan builds this also replays them for memory
// errors. docs/fuzzing.md lists what each regression input was.
#include "checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace fuzz_regression_test {

namespace fs = std::filesystem;

std::vector<fs::path> filesIn(const std::string& directory) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(GEARDYN_FUZZ_DIR) / directory)) {
    if (entry.is_regular_file() && entry.path().filename().string().front() != '.') files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string contents(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// Runs `check` on every file of `directory`; returns how many were accepted.
template <class Check>
int replay(const std::string& directory, Check check, std::size_t at_least) {
  const std::vector<fs::path> files = filesIn(directory);
  EXPECT_GE(files.size(), at_least) << directory;
  int accepted = 0;
  for (const fs::path& file : files) {
    try {
      accepted += check(contents(file)) ? 1 : 0;
    } catch (const std::exception& error) {
      ADD_FAILURE() << file << ": " << error.what();
    } catch (...) {
      ADD_FAILURE() << file << ": an exception that is not a std::exception";
    }
  }
  return accepted;
}

TEST(FuzzRegressions, Urdf) { replay("regressions/urdf", geardyn::fuzz::checkUrdf, 1); }

TEST(FuzzRegressions, Csv) { replay("regressions/csv", geardyn::fuzz::checkCsv, 0); }

// The seeds include the bundled models and the documents of tests/urdf_test.cpp: some
// load (the bundled ones, the tree), most are its error cases.
TEST(FuzzSeedCorpus, Urdf) { EXPECT_GE(replay("corpus/urdf", geardyn::fuzz::checkUrdf, 30), 3); }

TEST(FuzzSeedCorpus, Csv) { EXPECT_GE(replay("corpus/csv", geardyn::fuzz::checkCsv, 30), 10); }

}  // namespace fuzz_regression_test
