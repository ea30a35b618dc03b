// The `geardyn` tool end to end: runs the built binary (GEARDYN_CLI) on the bundled
// models and trajectories and on small files written here (URDF, SRDF, CSV), and checks
// its output against the library's rnea on the model geardyn::urdf::loadFile gives, its
// warnings, error messages and exit statuses, `template` piped into `torques`,
// --joints/--hold, and that `torques` streams: a 10^6-row input written into its standard
// input through a pipe, its peak memory against a 10^4-row one. The CSV is read here
// independently of the tool's own reader.
#include <geardyn/geardyn.hpp>
#include <geardyn/urdf.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using geardyn::RotorModel;
using Strings = std::vector<std::string>;

const std::string kExamples = GEARDYN_EXAMPLES_DIR;

std::string modelPath(const std::string& robot) { return kExamples + "/models/" + robot + ".urdf"; }
std::string trajectoryPath(const std::string& robot) { return kExamples + "/data/" + robot + ".csv"; }

std::string readFile(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  ASSERT_TRUE(file.good()) << path;
}

/// `text` as one word for /bin/sh.
std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// A CSV document split into lines and fields the simplest way (the test files have no
/// quotes or blanks).
std::vector<Strings> splitCsv(const std::string& text) {
  std::vector<Strings> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    Strings fields;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1) {
      fields.push_back(line.substr(start, comma - start));
    }
    fields.push_back(line.substr(start));
    rows.push_back(fields);
  }
  return rows;
}

double toDouble(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  EXPECT_TRUE(!text.empty() && *end == '\0') << "'" << text << "' is not a number";
  return value;
}

std::uint64_t bits(double value) {
  std::uint64_t out;
  std::memcpy(&out, &value, sizeof out);
  return out;
}

/// What the tool printed and returned.
struct Outcome {
  int status = -1;
  std::string out, err;
};

/// Each test gets an empty scratch directory for its files and for the tool's output.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::path(::testing::TempDir()) / "geardyn_cli_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr) << std::strerror(errno);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes `text` to a file named `name` in the scratch directory; returns its path.
  std::string file(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    writeFile(path, text);
    return path.string();
  }

  /// Runs `geardyn args...`, with standard input from the file `input` if given.
  Outcome run(const Strings& args, const std::string& input = "") const {
    std::string command = shellQuoted(GEARDYN_CLI);
    for (const std::string& arg : args) command += " " + shellQuoted(arg);
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    command += " <" + shellQuoted(input.empty() ? "/dev/null" : input) + " >" + shellQuoted(out.string()) + " 2>" +
               shellQuoted(err.string());
    const int status = std::system(command.c_str());
    Outcome result;
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;  // -1: killed by a signal
    result.out = readFile(out);
    result.err = readFile(err);
    return result;
  }

  /// Runs `geardyn args...`, which must fail with `status` and `message` in its standard
  /// error and nothing on its standard output.
  void expectFailure(const Strings& args, int status, const std::string& message) const {
    const Outcome result = run(args);
    std::string command = "geardyn";
    for (const std::string& arg : args) command += " " + arg;
    EXPECT_EQ(result.status, status) << command << "\n" << result.err;
    EXPECT_NE(result.err.find(message), std::string::npos)
        << command << "\nexpected in stderr: " << message << "\nstderr: " << result.err;
    EXPECT_EQ(result.out, "") << command;
  }

  /// Runs `geardyn args...` (standard input from `input` if given), which must fail with
  /// status 1 and `message` in its standard error after writing the output header and
  /// `rows` rows (the rows before the bad one: `torques` streams).
  void expectFailureAfterRows(const Strings& args, const std::string& message, std::size_t rows,
                              const std::string& input = "") const {
    const Outcome result = run(args, input);
    std::string command = "geardyn";
    for (const std::string& arg : args) command += " " + arg;
    EXPECT_EQ(result.status, 1) << command << "\n" << result.err;
    EXPECT_NE(result.err.find(message), std::string::npos)
        << command << "\nexpected in stderr: " << message << "\nstderr: " << result.err;
    EXPECT_EQ(std::count(result.out.begin(), result.out.end(), '\n'), static_cast<std::ptrdiff_t>(rows + 1))
        << command << ": the header and " << rows << " rows before the error\n" << result.out;
  }

  fs::path dir_;
};

/// Checks that `output` (the tool's CSV) holds, for each row of the states file `states`,
/// its t and the torques rnea gives on `model` in `mode`, bit for bit.
void expectTorques(const geardyn::Model<double>& model, RotorModel mode, const std::string& states,
                   const std::string& output) {
  const std::vector<Strings> input = splitCsv(readFile(states));
  const std::vector<Strings> got = splitCsv(output);
  ASSERT_FALSE(input.empty());
  ASSERT_EQ(got.size(), input.size()) << "one output row per input row, after the header";

  const Strings& header = input[0];
  const auto column = [&header](const std::string& name) {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return static_cast<int>(c);
    }
    return -1;
  };
  const int n = model.dof();
  const int time = column("t");
  Strings expected_header;
  if (time >= 0) expected_header.push_back("t");
  for (int i = 1; i <= n; ++i) expected_header.push_back("tau:" + model.jointName(i));
  ASSERT_EQ(got[0], expected_header);

  geardyn::Data<double> data(model);
  Eigen::VectorXd q(n), dq(n), ddq(n);
  for (std::size_t r = 1; r < input.size(); ++r) {
    for (int i = 1; i <= n; ++i) {
      q[i - 1] = toDouble(input[r].at(column("q:" + model.jointName(i))));
      dq[i - 1] = toDouble(input[r].at(column("dq:" + model.jointName(i))));
      ddq[i - 1] = toDouble(input[r].at(column("ddq:" + model.jointName(i))));
    }
    const Eigen::VectorXd& tau = geardyn::rnea(model, data, q, dq, ddq, mode);
    ASSERT_EQ(got[r].size(), expected_header.size()) << "row " << r;
    if (time >= 0) {
      EXPECT_EQ(got[r][0], input[r][time]) << "row " << r << ": t is copied as it is";
    }
    for (int j = 0; j < n; ++j) {
      const std::string& text = got[r][(time >= 0 ? 1 : 0) + j];
      EXPECT_EQ(bits(toDouble(text)), bits(tau[j])) << "row " << r << ", joint " << j + 1 << ": " << text
                                                    << " read back is not rnea's " << tau[j];
    }
  }
}

// ---- torques on the bundled models: equal to rnea --------------------------------

class Bundled : public Cli, public ::testing::WithParamInterface<std::string> {};

TEST_P(Bundled, TorquesEqualRneaInEachRotorModel) {
  const geardyn::Model<double> model = geardyn::urdf::loadFile(modelPath(GetParam()));
  const std::string states = trajectoryPath(GetParam());
  const Outcome by_default = run({"torques", modelPath(GetParam()), states});
  ASSERT_EQ(by_default.status, 0) << by_default.err;
  EXPECT_EQ(by_default.err, "");
  expectTorques(model, RotorModel::Complete, states, by_default.out);

  const std::vector<std::pair<std::string, RotorModel>> modes{
      {"complete", RotorModel::Complete}, {"approximate", RotorModel::Approximate}, {"rigid", RotorModel::Rigid}};
  for (const auto& [name, mode] : modes) {
    SCOPED_TRACE("--model " + name);
    const Outcome result = run({"torques", "--model", name, modelPath(GetParam()), states});
    ASSERT_EQ(result.status, 0) << result.err;
    expectTorques(model, mode, states, result.out);
    if (mode == RotorModel::Complete) {
      EXPECT_EQ(result.out, by_default.out) << "complete is the default";
    } else {
      EXPECT_NE(result.out, by_default.out) << "the rotor model changes the torques";
    }
  }
}

TEST_P(Bundled, GravityOptionReplacesTheModelsGravity) {
  const geardyn::Model<double> model = geardyn::urdf::loadFile(modelPath(GetParam()));
  const std::string states = trajectoryPath(GetParam());
  // Options after the operands, and a negative number right after --gravity.
  const Outcome result = run({"torques", modelPath(GetParam()), states, "--gravity", "-1.5", "2.25", "9.81", "--model",
                          "approximate"});
  ASSERT_EQ(result.status, 0) << result.err;
  expectTorques(model.withGravity(Eigen::Vector3d(-1.5, 2.25, 9.81)), RotorModel::Approximate, states, result.out);

  const Outcome standard = run({"torques", "--gravity", "0", "0", "-9.81", modelPath(GetParam()), states});
  ASSERT_EQ(standard.status, 0) << standard.err;
  EXPECT_EQ(standard.out, run({"torques", modelPath(GetParam()), states}).out) << "the default is 0 0 -9.81";
}

TEST_P(Bundled, DashReadsStandardInput) {
  const std::string states = trajectoryPath(GetParam());
  const Outcome from_file = run({"torques", modelPath(GetParam()), states});
  const Outcome from_stdin = run({"torques", modelPath(GetParam()), "-"}, states);
  ASSERT_EQ(from_stdin.status, 0) << from_stdin.err;
  EXPECT_EQ(from_stdin.out, from_file.out);
}

TEST_P(Bundled, InfoListsTheModelAndIsReproducible) {
  const geardyn::Model<double> model = geardyn::urdf::loadFile(modelPath(GetParam()));
  const Outcome result = run({"info", modelPath(GetParam())});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err, "");
  for (const char* section :
       {"moving joints", "Joints, in model order", "Rotors:", "Augmented links", "over 500", "max|tau_complete"}) {
    EXPECT_NE(result.out.find(section), std::string::npos) << section;
  }
  // Each joint in model order, in each of the four tables.
  std::size_t at = 0;
  for (int table = 0; table < 4; ++table) {
    for (int i = 1; i <= model.dof(); ++i) {
      const std::string name = table == 2 ? model.linkName(i) : model.jointName(i);
      const std::size_t found = result.out.find("  " + std::to_string(i) + "  " + name + " ", at);
      ASSERT_NE(found, std::string::npos) << "table " << table << ": " << i << " " << name;
      at = found;
    }
  }
  EXPECT_EQ(run({"info", modelPath(GetParam())}).out, result.out);
}

INSTANTIATE_TEST_SUITE_P(Cli, Bundled, ::testing::Values("elbow", "puma560"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// ---- torques on files written here ------------------------------------------------

/// A few elbow states with every column, as "name,name,...\nvalue,...\n".
std::string elbowStates(const Strings& columns) {
  std::string text;
  for (std::size_t c = 0; c < columns.size(); ++c) text += (c ? "," : "") + columns[c];
  text += "\n";
  for (int r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      text += (c ? "," : "") + (columns[c] == "note" ? std::string("x") : std::to_string(0.1 * r + 0.01 * c - 0.3));
    }
    text += "\n";
  }
  return text;
}

const Strings kElbowColumns{"t",
                            "q:shoulder_yaw",   "q:shoulder_pitch",   "q:elbow",
                            "dq:shoulder_yaw",  "dq:shoulder_pitch",  "dq:elbow",
                            "ddq:shoulder_yaw", "ddq:shoulder_pitch", "ddq:elbow"};

TEST_F(Cli, ColumnsInAnyOrderOthersIgnoredNoTime) {
  const Strings columns{"ddq:elbow", "note", "q:elbow", "dq:shoulder_pitch", "q:shoulder_yaw", "ddq:shoulder_yaw",
                        "dq:elbow", "q:shoulder_pitch", "ddq:shoulder_pitch", "dq:shoulder_yaw"};
  const std::string states = file("shuffled.csv", elbowStates(columns));
  const Outcome result = run({"torques", modelPath("elbow"), states});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out.substr(0, result.out.find('\n')), "tau:shoulder_yaw,tau:shoulder_pitch,tau:elbow");
  expectTorques(geardyn::urdf::loadFile(modelPath("elbow")), RotorModel::Complete, states, result.out);
}

TEST_F(Cli, CrlfBlankLinesAndNoFinalNewline) {
  const std::string lf = elbowStates(kElbowColumns);
  std::string crlf;
  for (const char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const Outcome expected = run({"torques", modelPath("elbow"), file("lf.csv", lf)});
  ASSERT_EQ(expected.status, 0) << expected.err;
  for (const std::string& text : {crlf, lf.substr(0, lf.size() - 1), crlf.substr(0, crlf.size() - 2), lf + "\n\n"}) {
    const Outcome result = run({"torques", modelPath("elbow"), file("variant.csv", text)});
    EXPECT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.out, expected.out);
  }
}

TEST_F(Cli, HeaderOnlyGivesHeaderOnly) {
  const std::string states = elbowStates(kElbowColumns);
  const Outcome only = run({"torques", modelPath("elbow"), file("only.csv", states.substr(0, states.find('\n') + 1))});
  ASSERT_EQ(only.status, 0) << only.err;
  EXPECT_EQ(only.out, "t,tau:shoulder_yaw,tau:shoulder_pitch,tau:elbow\n");
}

// ---- errors: message on stderr, non-zero status, nothing on stdout -----------------

TEST_F(Cli, UsageWithoutArguments) {
  const Outcome result = run({});
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.err.rfind("Usage: geardyn <command>", 0), 0u) << result.err;
  EXPECT_EQ(result.out, "");
}

TEST_F(Cli, HelpOfEachCommand) {
  const std::vector<std::pair<Strings, std::string>> cases{
      {{"--help"}, "Usage: geardyn <command>"},          {{"-h"}, "Usage: geardyn <command>"},
      {{"info", "--help"}, "Usage: geardyn info"},       {{"info", "x.urdf", "-h"}, "Usage: geardyn info"},
      {{"torques", "--help"}, "Usage: geardyn torques"}, {{"torques", "--model", "rigid", "-h"}, "Usage: geardyn torques"}};
  for (const auto& [args, usage] : cases) {
    const Outcome result = run(args);
    EXPECT_EQ(result.status, 0) << args[0];
    EXPECT_EQ(result.out.rfind(usage, 0), 0u) << result.out;
    EXPECT_EQ(result.err, "");
  }
  const Outcome version = run({"--version"});
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out, std::string("geardyn ") + geardyn::version_string + "\n");
}

TEST_F(Cli, CommandLineErrorsExitTwo) {
  const std::string model = modelPath("elbow"), states = trajectoryPath("elbow");
  expectFailure({"frobnicate"}, 2, "geardyn: unknown command 'frobnicate'\nTry 'geardyn --help'.");
  expectFailure({"--frobnicate"}, 2, "geardyn: unknown option '--frobnicate'");
  expectFailure({"info"}, 2, "geardyn: info: expected one argument, MODEL.urdf\nTry 'geardyn info --help'.");
  expectFailure({"info", model, model}, 2, "info: expected one argument");
  expectFailure({"info", "--all", model}, 2, "info: unknown option '--all'");
  expectFailure({"torques", model}, 2, "torques: expected two arguments, MODEL.urdf and STATES.csv");
  expectFailure({"torques", model, states, "-v"}, 2, "torques: unknown option '-v'\nTry 'geardyn torques --help'.");
  expectFailure({"torques", "--model", "exact", model, states}, 2,
                "torques: --model: unknown model 'exact' (complete, approximate or rigid)");
  expectFailure({"torques", model, states, "--model"}, 2, "torques: --model needs a value");
  expectFailure({"torques", model, states, "--gravity", "0", "-9.81"}, 2, "torques: --gravity needs 3 numbers: GX GY GZ");
  expectFailure({"torques", "--gravity", "0", "0", model, states}, 2,
                "torques: --gravity: '" + model + "' is not a number");
  expectFailure({"torques", model, states, "--gravity", "0", "nan", "1"}, 2, "--gravity: 'nan' is not a finite number");
}

TEST_F(Cli, DoubleDashEndsTheOptions) {
  const std::string model = modelPath("elbow"), states = trajectoryPath("elbow");
  const Outcome result = run({"torques", "--model", "rigid", "--", model, states});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, run({"torques", "--model", "rigid", model, states}).out);
  expectFailure({"torques", model, "--", "--model"}, 1, "geardyn: --model: cannot open");
}

TEST_F(Cli, MissingFiles) {
  const std::string missing = (dir_ / "missing").string();
  expectFailure({"torques", missing + ".urdf", trajectoryPath("elbow")}, 1, missing + ".urdf: cannot open");
  expectFailure({"info", missing + ".urdf"}, 1, missing + ".urdf: cannot open");
  expectFailure({"torques", modelPath("elbow"), missing + ".csv"}, 1,
                "geardyn: " + missing + ".csv: cannot open: No such file or directory");
}

TEST_F(Cli, BadXmlNamesTheLine) {
  const std::string model = file("bad.urdf", "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
  expectFailure({"info", model}, 1, "geardyn: " + model + ":3: XML error");
  expectFailure({"torques", model, trajectoryPath("elbow")}, 1, "geardyn: " + model + ":3: XML error");
}

TEST_F(Cli, BadStates) {
  const std::string model = modelPath("elbow");
  const std::string good = elbowStates(kElbowColumns);
  const std::string header = good.substr(0, good.find('\n') + 1);
  const auto states = [this](const std::string& text) { return file("STATES.csv", text); };
  const std::string path = (dir_ / "STATES.csv").string();

  // Problems of the header: nothing written.
  Strings without_dq(kElbowColumns);
  without_dq.erase(without_dq.begin() + 6);  // dq:elbow
  expectFailure({"torques", model, states(elbowStates(without_dq))}, 1, "geardyn: " + path + ": no column 'dq:elbow'");
  const std::string row = "0,0.1,0.2,0.3,1,2,3,-1,-2,-3\n";
  expectFailure({"torques", model, states("q:elbow," + header + "0," + row)}, 1,
                path + ":1: column 'q:elbow' appears twice (columns 1 and 5)");
  expectFailure({"torques", model, states("")}, 1, path + ": empty file, expected a header row");
  expectFailure({"torques", model, "-"}, 1, "<stdin>: empty file");  // stdin is /dev/null

  // A bad row: the rows before it are written (the tool streams), then the error.
  expectFailureAfterRows({"torques", model, states(header + row + row + "0,0.1,0.2,abc,1,2,3,-1,-2,-3\n" + row)},
                         path + ":4: column 'q:elbow' (4): 'abc' is not a number", 2);
  expectFailureAfterRows({"torques", model, states(header + row + "0,0.1,0.2,1.5x,1,2,3,-1,-2,-3\n")},
                         path + ":3: column 'q:elbow' (4): '1.5x' is not a number", 1);
  expectFailureAfterRows({"torques", model, states(header + "0,0.1,0.2,0.3,1,,3,-1,-2,-3\r\n")},
                         path + ":2: column 'dq:shoulder_pitch' (6): '' is not a number", 0);
  expectFailureAfterRows({"torques", model, states(header + "0,0.1,0.2,0.3,1,2,3,-1,-2,nan\n")},
                         path + ":2: column 'ddq:elbow' (10): 'nan' is not a finite number", 0);
  expectFailureAfterRows({"torques", model, states(header + "0,0.1,0.2,0.3,1,2,3,-1,-2,-inf\n")},
                         "(10): '-inf' is not a finite number", 0);
  expectFailureAfterRows({"torques", model, states(header + row + "0,0.1,0.2,0.3,1,2,3,-1,-2\n")},
                         path + ":3: too few fields (9, the header has 10)", 1);
  expectFailureAfterRows({"torques", model, states(header + "0,0.1,0.2,0.3,1,2,3,-1,-2,-3,4\n" + row)},
                         path + ":2: too many fields (11, the header has 10)", 0);
  expectFailureAfterRows({"torques", model, states(header + row + "0,0.1,0.2,0.3,1e300,2,3,-1,-2,-3\n")},
                         path + ":3: the torques are not finite numbers", 1);
  expectFailureAfterRows({"torques", model, "-"}, "<stdin>:3: column 'q:elbow' (4): 'abc' is not a number", 1,
                         states(header + row + "0,0.1,0.2,abc,1,2,3,-1,-2,-3\n"));
}

}  // namespace
