// The `geardyn` tool end to end: runs the built binary (GEARDYN_CLI) on the bundled
// models and trajectories and on small files written here (URDF, SRDF, CSV), and checks
// its output against the library's rnea on the model geardyn::urdf::loadFile gives, its
// warnings, error messages and exit statuses, `template` piped into `torques`,
// --joints/--hold, a floating base (--floating-base on the Mini Cheetah, a URDF `floating`
// joint: the free-flyer's columns, its quaternion check, what `info` says of the base),
// a differential (`torques --motor-torques` against Γᵀ τ_m = τ solved by hand, its errors;
// `info`'s diagonal-only armature), and that `torques` streams: a 10^6-row input written into its standard
// input through a pipe, its peak memory against a 10^4-row one. The CSV is read here
// independently of the tool's own reader.
#include <geardyn/geardyn.hpp>
#include <geardyn/urdf.hpp>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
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
  // One coordinate per joint (a fixed base); expectTorquesByName handles a free-flyer.
  ASSERT_FALSE(model.hasFloatingBase());
  const int n = model.jointCount();
  ASSERT_EQ(model.nv(), n);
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

/// The torques rnea gives on `model` in `mode` at (q, dq, ddq), as the tool writes them.
Strings rneaText(const geardyn::Model<double>& model, RotorModel mode, const Eigen::VectorXd& q,
                 const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) {
  geardyn::Data<double> data(model);
  const Eigen::VectorXd& tau = geardyn::rnea(model, data, q, dq, ddq, mode);
  Strings out;
  for (int j = 0; j < model.nv(); ++j) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", tau[j]);
    out.push_back(text);
  }
  return out;
}

/// `fields` joined with commas.
std::string joined(const Strings& fields) {
  std::string text;
  for (std::size_t i = 0; i < fields.size(); ++i) text += (i ? "," : "") + fields[i];
  return text;
}

/// The lines of `text`.
Strings lines(const std::string& text) {
  Strings out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// A two-joint arm without transmissions (j1 about z, then j2 about y), with limits on
/// j1 only, a <dynamics> on j2, and `extra` inside <robot>.
std::string twoJointArm(const std::string& extra = "") {
  return R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.5" upper="1.5" velocity="2" effort="10"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0 0 0.2"/><mass value="2"/><inertia ixx="0.02" iyy="0.02" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="j2" type="continuous">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.7" friction="0.25"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.3 0 0"/><mass value="1.5"/><inertia ixx="0.01" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
)" + extra + "</robot>\n";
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
  // Each joint in model order in the joints, links and comparison tables; each rotor in
  // model.rotors() order, with its coupling row, in the rotors table.
  std::size_t at = 0;
  for (int table = 0; table < 4; ++table) {
    const int rows = table == 1 ? static_cast<int>(model.rotors().size()) : model.jointCount();
    for (int i = 1; i <= rows; ++i) {
      const geardyn::Rotor<double>* rotor = table == 1 ? &model.rotors()[static_cast<std::size_t>(i - 1)] : nullptr;
      const std::string name = rotor ? rotor->name : table == 2 ? model.linkName(i) : model.jointName(i);
      const std::size_t found = result.out.find("  " + std::to_string(i) + "  " + name + " ", at);
      ASSERT_NE(found, std::string::npos) << "table " << table << ": " << i << " " << name;
      at = found;
      if (!rotor) continue;
      ASSERT_EQ(rotor->coupling.size(), 1u);
      const std::string coupling = "  " + model.jointName(rotor->coupling[0].joint) + ":";
      EXPECT_LT(result.out.find(coupling, found), result.out.find('\n', found)) << name << ": " << coupling;
    }
  }
  EXPECT_EQ(run({"info", modelPath(GetParam())}).out, result.out);
}

TEST_P(Bundled, TemplatePipedIntoTorquesGivesTheZeroStateTorques) {
  const std::string model_path = modelPath(GetParam());
  const geardyn::Model<double> model = geardyn::urdf::loadFile(model_path);
  ASSERT_FALSE(model.hasFloatingBase()) << "FloatingBaseTemplatePipedIntoTorques covers a free-flyer";
  const int n = model.jointCount();
  const Outcome states = run({"template", model_path});
  ASSERT_EQ(states.status, 0) << states.err;
  EXPECT_EQ(states.err, "");
  Strings header{"t"}, zeros{"0"};
  for (const char* prefix : {"q:", "dq:", "ddq:"}) {
    for (int i = 1; i <= n; ++i) {
      header.push_back(prefix + model.jointName(i));
      zeros.push_back("0");
    }
  }
  EXPECT_EQ(states.out, joined(header) + "\n" + joined(zeros) + "\n");

  // The first's standard output into the second's standard input.
  const Outcome result = run({"torques", model_path, "-"}, file("template.csv", states.out));
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err, "") << "the zero state is within the limits";
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Strings tau_header{"t"};
  for (int i = 1; i <= n; ++i) tau_header.push_back("tau:" + model.jointName(i));
  EXPECT_EQ(result.out, joined(tau_header) + "\n0," + joined(rneaText(model, RotorModel::Complete, zero, zero, zero)) +
                            "\n");

  // And through a real pipe.
  const fs::path piped = dir_ / "piped";
  const std::string command = shellQuoted(GEARDYN_CLI) + " template " + shellQuoted(model_path) + " | " +
                              shellQuoted(GEARDYN_CLI) + " torques " + shellQuoted(model_path) + " - >" +
                              shellQuoted(piped.string());
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_EQ(readFile(piped), result.out);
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

// ---- template, --joints and --hold -------------------------------------------------

TEST_F(Cli, TemplateJointsGivesThoseColumnsInModelOrder) {
  const Outcome result = run({"template", "--joints", "elbow,shoulder_yaw", modelPath("elbow")});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, "t,q:shoulder_yaw,q:elbow,dq:shoulder_yaw,dq:elbow,ddq:shoulder_yaw,ddq:elbow\n0,0,0,0,0,0,0\n");
}

TEST_F(Cli, TemplateKeepsQWithinTheLimits) {
  // j1's limits are [0.5, 1.5]: its q is 0.5, the nearest to 0; j2 is continuous.
  const std::string model = file("arm.urdf", twoJointArm());
  const Outcome result = run({"template", model});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, "t,q:j1,q:j2,dq:j1,dq:j2,ddq:j1,ddq:j2\n0,0.5,0,0,0,0,0\n");
  const Outcome torques = run({"torques", model, "-"}, file("template.csv", result.out));
  ASSERT_EQ(torques.status, 0) << torques.err;
  EXPECT_EQ(torques.err, "") << "no limits warning";
}

/// Elbow states with only the elbow's columns (and t), and the values they hold.
struct ElbowOnly {
  std::string text;
  std::vector<Eigen::Vector3d> rows;  // q, dq, ddq of the elbow
};

ElbowOnly elbowOnlyStates() {
  ElbowOnly states{"t,ddq:elbow,q:elbow,dq:elbow,q:shoulder_yaw\n", {}};  // q:shoulder_yaw is held: ignored
  for (int r = 0; r < 3; ++r) {
    const Eigen::Vector3d row(0.25 * r - 0.5, 0.5 * r - 1.0, 2.0 - r);
    states.rows.push_back(row);
    states.text += std::to_string(r) + "," + std::to_string(row[2]) + "," + std::to_string(row[0]) + "," +
                   std::to_string(row[1]) + ",99\n";
  }
  return states;
}

/// Checks that `output` holds, for each row of `states`, rnea on the elbow at the held
/// positions `held` (shoulder_yaw, shoulder_pitch) and the row's elbow values.
void expectHeldTorques(const ElbowOnly& states, const Eigen::Vector2d& held, const std::string& output) {
  const geardyn::Model<double> model = geardyn::urdf::loadFile(modelPath("elbow"));
  Strings expected{"t,tau:shoulder_yaw,tau:shoulder_pitch,tau:elbow"};
  for (std::size_t r = 0; r < states.rows.size(); ++r) {
    const Eigen::Vector3d& row = states.rows[r];
    const Eigen::Vector3d q(held[0], held[1], row[0]), dq(0, 0, row[1]), ddq(0, 0, row[2]);
    expected.push_back(std::to_string(r) + "," + joined(rneaText(model, RotorModel::Complete, q, dq, ddq)));
  }
  EXPECT_EQ(lines(output), expected);
}

TEST_F(Cli, JointsHoldsTheOthersAtZeroOrAtHold) {
  const ElbowOnly states = elbowOnlyStates();
  const std::string path = file("elbow_only.csv", states.text);
  const std::string model = modelPath("elbow");

  const Outcome at_zero = run({"torques", "--joints", "elbow", model, path});
  ASSERT_EQ(at_zero.status, 0) << at_zero.err;
  EXPECT_EQ(at_zero.err, "");
  expectHeldTorques(states, Eigen::Vector2d(0, 0), at_zero.out);

  const Outcome held = run({"torques", "--joints", "elbow", "--hold", "shoulder_yaw=0.3,shoulder_pitch=-0.2", model, path});
  ASSERT_EQ(held.status, 0) << held.err;
  expectHeldTorques(states, Eigen::Vector2d(0.3, -0.2), held.out);

  // Repeated, the later one overrides.
  const Outcome later = run({"torques", "--hold", "shoulder_yaw=1", "--joints", "elbow", "--hold", "shoulder_pitch=-0.2",
                             "--hold", "shoulder_yaw=0.3", model, path});
  ASSERT_EQ(later.status, 0) << later.err;
  EXPECT_EQ(later.out, held.out);

  // template --joints gives the file this needs.
  const Outcome header = run({"template", "--joints", "elbow", model});
  ASSERT_EQ(header.status, 0) << header.err;
  const Outcome from_template = run({"torques", "--joints", "elbow", "--hold", "shoulder_pitch=0.5", model, "-"},
                                    file("template.csv", header.out));
  ASSERT_EQ(from_template.status, 0) << from_template.err;
  const geardyn::Model<double> loaded = geardyn::urdf::loadFile(model);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  EXPECT_EQ(lines(from_template.out).at(1),
            "0," + joined(rneaText(loaded, RotorModel::Complete, Eigen::Vector3d(0, 0.5, 0), zero, zero)));

  // Only the columns of --joints are needed.
  expectFailure({"torques", "--joints", "elbow,shoulder_pitch", model, path}, 1,
                "geardyn: " + path + ": no column 'q:shoulder_pitch'");
}

TEST_F(Cli, HeldJointOutsideItsLimitsIsAWarning) {
  const ElbowOnly states = elbowOnlyStates();
  const Outcome result = run({"torques", "--joints", "elbow", "--hold", "shoulder_pitch=-1", modelPath("elbow"),
                              file("elbow_only.csv", states.text)});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err,
            "geardyn: warning: --hold: joint 'shoulder_pitch' is held at -1, outside its limits [-0.785398, 3.92699] rad\n");
  expectHeldTorques(states, Eigen::Vector2d(0, -1), result.out);
}

TEST_F(Cli, JointsAndHoldErrorsExitTwo) {
  const std::string model = modelPath("elbow"), states = trajectoryPath("elbow");
  const std::string srdf = file("elbow.srdf", "<robot name=\"elbow\"><group_state name=\"home\" group=\"arm\">"
                                              "<joint name=\"elbow\" value=\"0.1\"/></group_state></robot>\n");
  const std::string joints = " (its moving joints: 'shoulder_yaw', 'shoulder_pitch', 'elbow')";
  expectFailure({"torques", "--joints", "elbow,wrist,hand", model, states}, 2,
                "geardyn: torques: --joints: 'wrist', 'hand' are not moving joints of " + model + joints +
                    "\nTry 'geardyn torques --help'.");
  expectFailure({"template", "--joints", "wrist", model}, 2,
                "geardyn: template: --joints: 'wrist' is not a moving joint of " + model + joints +
                    "\nTry 'geardyn template --help'.");
  expectFailure({"torques", "--joints", "elbow,,shoulder_yaw", model, states}, 2,
                "torques: --joints: an empty joint name in 'elbow,,shoulder_yaw'");
  expectFailure({"torques", "--joints", "elbow,elbow", model, states}, 2, "torques: --joints: 'elbow' is given twice");
  expectFailure({"torques", model, states, "--joints"}, 2, "torques: --joints needs a value: joint names A,B,...");
  expectFailure({"torques", "--hold", "shoulder_yaw=1", model, states}, 2,
                "torques: --hold needs --joints: without it every joint is read from " + states);
  expectFailure({"torques", "--joints", "elbow", "--hold", "elbow=1", model, states}, 2,
                "torques: --hold: joint 'elbow' is also in --joints (its values come from " + states + ")");
  expectFailure({"torques", "--joints", "elbow", "--hold", "wrist=1,shoulder_yaw=2,hand=0", model, states}, 2,
                "torques: --hold: 'wrist', 'hand' are not moving joints of " + model + joints);
  expectFailure({"torques", "--joints", "elbow", "--hold", "shoulder_yaw=abc", model, states}, 2,
                "torques: --hold shoulder_yaw=abc: 'abc' is not a number");
  expectFailure({"torques", "--joints", "elbow", "--hold", "=1", model, states}, 2,
                "torques: --hold: '=1' has no joint name before '='");
  expectFailure({"torques", "--joints", "elbow", "--hold", "shoulder_yaw=1,", model, states}, 2,
                "torques: --hold: an empty item in 'shoulder_yaw=1,'");
  expectFailure({"torques", "--joints", "elbow", "--hold", "home", model, states}, 2,
                "torques: --hold home: a group state (a name without '=') needs --srdf FILE");
  expectFailure({"torques", "--srdf", srdf, "--joints", "elbow", "--hold", "away", model, states}, 2,
                "torques: --hold: " + srdf + " has no group state 'away' (its group states: 'home')");
  expectFailure({"template", "--hold", "home", model}, 2, "template: unknown option '--hold'");
  expectFailure({"template", model, model}, 2, "template: expected one argument, MODEL.urdf");
  expectFailure({"template"}, 2, "template: expected one argument, MODEL.urdf");
}

// ---- SRDF: rotor parameters and group states ---------------------------------------

/// An SRDF for the elbow: rotor data for `joint` (I_m `inertia`, gear ratio `ratio`), a
/// group state 'home' that also names a floating root joint, and a state 'bent'.
std::string srdfWithRotor(const std::string& joint, double inertia, double ratio) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"elbow\">\n"
         "  <group_state name=\"home\" group=\"arm\">\n"
         "    <joint name=\"root_joint\" value=\"0 0 0 0 0 0 1\"/>\n"
         "    <joint name=\"shoulder_yaw\" value=\"0.4\"/>\n"
         "    <joint name=\"shoulder_pitch\" value=\"0.7\"/>\n"
         "    <joint name=\"elbow\" value=\"1.1\"/>\n"
         "  </group_state>\n"
         "  <group_state name=\"bent\" group=\"arm\">\n"
         "    <joint name=\"shoulder_pitch\" value=\"1.2\"/>\n"
         "  </group_state>\n"
         "  <rotor_params>\n"
         "    <joint name=\"" + joint + "\" mass=\"" + std::to_string(inertia) + "\" gear_ratio=\"" +
         std::to_string(ratio) + "\"/>\n"
         "  </rotor_params>\n</robot>\n";
}

TEST_F(Cli, SrdfRotorParamsAddKr2ImOnTheJoint) {
  // j2 of the arm has no transmission: the SRDF gives it I_m = 0.002, k_r = 50, which the
  // approximate model adds as k_r^2 I_m = 5 to the diagonal of B: tau_j2 grows by 5 ddq_j2.
  const std::string model = file("arm.urdf", twoJointArm());
  const std::string srdf = file("arm.srdf", "<robot name=\"arm\"><rotor_params>"
                                            "<joint name=\"j2\" mass=\"0.002\" gear_ratio=\"50\"/>"
                                            "</rotor_params></robot>\n");
  const std::string states = file("arm.csv", "q:j1,q:j2,dq:j1,dq:j2,ddq:j1,ddq:j2\n"
                                             "0.5,0.3,0.2,-1,1.5,-2\n1,-0.4,1,0.5,-3,4\n");
  const Outcome without = run({"torques", "--model", "approximate", model, states});
  const Outcome with = run({"torques", "--model", "approximate", "--srdf", srdf, model, states});
  ASSERT_EQ(without.status, 0) << without.err;
  ASSERT_EQ(with.status, 0) << with.err;
  EXPECT_EQ(with.err, "");
  const std::vector<Strings> a = splitCsv(without.out), b = splitCsv(with.out);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  const double ddq_j2[] = {-2, 4};
  for (std::size_t r = 1; r < 3; ++r) {
    EXPECT_EQ(b[r][0], a[r][0]) << "row " << r << ": j1 does not change";
    EXPECT_NEAR(toDouble(b[r][1]) - toDouble(a[r][1]), 2500 * 0.002 * ddq_j2[r - 1], 1e-12) << "row " << r;
  }
  // And the tool's torques are the library's on the model loaded with the SRDF.
  geardyn::urdf::LoadOptions options;
  options.srdf = srdf;
  expectTorques(geardyn::urdf::loadFile(model, options), RotorModel::Approximate, states, with.out);
}

TEST_F(Cli, SrdfOnTheBundledElbowEqualsTheLibrary) {
  const std::string srdf = file("elbow.srdf", srdfWithRotor("elbow", 0.0003, -60));
  geardyn::urdf::LoadOptions options;
  options.srdf = srdf;
  geardyn::urdf::LoadReport report;
  const geardyn::Model<double> model = geardyn::urdf::loadFile(modelPath("elbow"), options, &report);
  const Outcome result = run({"torques", "--srdf", srdf, modelPath("elbow"), trajectoryPath("elbow")});
  ASSERT_EQ(result.status, 0) << result.err;
  std::string warnings;
  for (const auto& warning : report.warnings) warnings += "geardyn: warning: " + warning.text() + "\n";
  EXPECT_NE(warnings, "") << "the SRDF replaces the URDF's rotor data: a warning";
  EXPECT_EQ(result.err, warnings);
  expectTorques(model, RotorModel::Complete, trajectoryPath("elbow"), result.out);
  EXPECT_NE(result.out, run({"torques", modelPath("elbow"), trajectoryPath("elbow")}).out);
}

TEST_F(Cli, HoldAGroupState) {
  const std::string srdf = file("elbow.srdf", srdfWithRotor("elbow", 0.0002, -53.71));
  const ElbowOnly states = elbowOnlyStates();
  const std::string path = file("elbow_only.csv", states.text);
  const std::string model = modelPath("elbow");
  const std::string ignored =
      "geardyn: warning: " + srdf + ": group state 'home' names joints that are not moving joints of " + model +
      ", ignored: 'root_joint'\n";

  // home's elbow value is not used: the column gives it.
  const Outcome home = run({"torques", "--srdf", srdf, "--joints", "elbow", "--hold", "home", model, path});
  ASSERT_EQ(home.status, 0) << home.err;
  EXPECT_EQ(home.err, ignored);
  expectHeldTorques(states, Eigen::Vector2d(0.4, 0.7), home.out);

  // A later joint=value overrides the state, a later state the earlier one.
  const Outcome overridden = run({"torques", "--srdf", srdf, "--joints", "elbow", "--hold", "home,shoulder_pitch=-0.3",
                                  model, path});
  ASSERT_EQ(overridden.status, 0) << overridden.err;
  expectHeldTorques(states, Eigen::Vector2d(0.4, -0.3), overridden.out);
  const Outcome bent = run({"torques", "--srdf", srdf, "--joints", "elbow", "--hold", "home", "--hold", "bent", model, path});
  ASSERT_EQ(bent.status, 0) << bent.err;
  expectHeldTorques(states, Eigen::Vector2d(0.4, 1.2), bent.out);
}

// ---- warnings, --strict, several errors ----------------------------------------------

TEST_F(Cli, LoaderWarningsOnStderrStrictMakesThemErrors) {
  // A mimic joint loaded as an independent joint (--mimic independent): a warning on the
  // <mimic> line.
  const std::string model =
      file("mimic.urdf", twoJointArm(R"(  <joint name="j3" type="revolute">
    <parent link="l2"/><child link="l3"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/>
    <mimic joint="j2"/>
  </joint>
  <link name="l3"/>
)"));
  const std::string warning = model + ":24: joint 'j3' mimics joint 'j2'";
  for (const Strings& args : {Strings{"info", "--mimic", "independent", model}, Strings{"template", model, "--mimic", "independent"}}) {
    const Outcome result = run(args);
    EXPECT_EQ(result.status, 0) << args[0] << ": " << result.err;
    EXPECT_EQ(result.err.rfind("geardyn: warning: " + warning, 0), 0u) << args[0] << ": " << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_NE(result.out, "");
  }
  const Outcome torques = run({"torques", "--mimic", "independent", model, "-"},
                               file("zero.csv", run({"template", "--mimic", "independent", model}).out));
  EXPECT_EQ(torques.status, 0) << torques.err;
  EXPECT_EQ(torques.err.rfind("geardyn: warning: " + warning, 0), 0u) << torques.err;

  expectFailure({"info", "--strict", "--mimic", "independent", model}, 1, "geardyn: " + warning);
  expectFailure({"template", model, "--mimic", "independent", "--strict"}, 1, "(an error with strict loading)");
  expectFailure({"torques", "--strict", "--mimic", "independent", model, trajectoryPath("elbow")}, 1,
                "geardyn: " + warning);
}

TEST_F(Cli, MimicJointsFollowAndTheirColumnsAreIgnored) {
  const std::string model =
      file("follow.urdf", twoJointArm(R"(  <joint name="j3" type="revolute">
    <parent link="l2"/><child link="l3"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/>
    <mimic joint="j2" multiplier="-2" offset="0.5"/>
  </joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
)"));
  const Outcome info = run({"info", model});
  EXPECT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(info.err, "");
  EXPECT_NE(info.out.find("Mimic joint 'j3' follows 'j2': q = -2 q_j2 + 0.5 (no columns of its own)"), std::string::npos)
      << info.out;
  const Outcome header = run({"template", model});
  EXPECT_EQ(header.status, 0) << header.err;
  EXPECT_EQ(header.out.find("j3"), std::string::npos) << "no column for the mimic joint: " << header.out;
  const std::string states = file("with_mimic.csv", "t,q:j1,q:j2,q:j3,dq:j1,dq:j2,ddq:j1,ddq:j2\n0,0,0,9,0,0,0,0\n");
  const Outcome torques = run({"torques", model, states});
  EXPECT_EQ(torques.status, 0) << torques.err;
  EXPECT_NE(torques.err.find("column 'q:j3' is ignored: joint 'j3' is a mimic joint of 'j2' and follows it"),
            std::string::npos)
      << torques.err;
  EXPECT_EQ(torques.out.find("j3"), std::string::npos) << torques.out;
}

// The bundled Panda with its fingers (docs/models.md): panda_finger_joint2 follows
// panda_finger_joint1 (<mimic joint="panda_finger_joint1"/>: multiplier 1, offset 0).
TEST_F(Cli, BundledPandaFingersInfoListsTheMimicJointAndItsSource) {
  const Outcome info = run({"info", modelPath("panda_fingers")});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(info.err, "") << "no warning: the mimic finger follows its source";
  EXPECT_NE(info.out.find("9 moving joints"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("Mimic joint 'panda_finger_joint2' follows 'panda_finger_joint1': q = 1 "
                          "q_panda_finger_joint1 + 0 (no columns of its own)"),
            std::string::npos)
      << info.out;
  // The comparison of the usual and the complete model has a row per coordinate: none for
  // the mimic finger.
  const std::size_t comparison = info.out.find("max|tau_complete");
  ASSERT_NE(comparison, std::string::npos) << info.out;
  EXPECT_NE(info.out.find("panda_finger_joint1", comparison), std::string::npos);
  EXPECT_EQ(info.out.find("panda_finger_joint2", comparison), std::string::npos) << info.out.substr(comparison);

  const Outcome states = run({"template", modelPath("panda_fingers")});
  ASSERT_EQ(states.status, 0) << states.err;
  EXPECT_EQ(states.out.find("panda_finger_joint2"), std::string::npos) << states.out;
  EXPECT_NE(states.out.find("q:panda_finger_joint1"), std::string::npos) << states.out;
}

// `geardyn torques` on the bundled trajectory: one column per independent coordinate (8,
// the mimic finger has none), and tau = P^T tau_tree by virtual work, where tau_tree is
// rnea on the same file loaded with its mimic finger as an independent joint
// (--mimic independent's model) at q_finger2 = q_finger1, and P^T adds the mimic finger's
// torque to its source's (times the multiplier, 1).
TEST_F(Cli, BundledPandaFingersTorquesAreTheIndependentJointsByVirtualWork) {
  const std::string model_path = modelPath("panda_fingers"), states = trajectoryPath("panda_fingers");
  geardyn::urdf::LoadOptions independent;
  independent.mimic_joints = geardyn::urdf::LoadOptions::MimicJoints::Independent;
  geardyn::urdf::LoadReport report;
  const geardyn::Model<double> tree = geardyn::urdf::loadFile(model_path, independent, &report);
  ASSERT_FALSE(tree.hasMimicJoints());
  ASSERT_EQ(tree.nv(), 9);
  const Strings arm{"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                    "panda_joint5", "panda_joint6", "panda_joint7", "panda_finger_joint1"};
  const std::vector<int> arm_joints = tree.jointIndices(arm);
  const int mimic = tree.jointIndices({"panda_finger_joint2"})[0];

  const std::vector<Strings> input = splitCsv(readFile(states));
  ASSERT_GT(input.size(), 100u);
  const auto column = [&input](const std::string& name) {
    const auto at = std::find(input[0].begin(), input[0].end(), name);
    EXPECT_NE(at, input[0].end()) << name;
    return static_cast<std::size_t>(at - input[0].begin());
  };
  Strings expected_header{"t"};
  for (const std::string& name : arm) expected_header.push_back("tau:" + name);

  for (const auto& [name, mode] : std::vector<std::pair<std::string, RotorModel>>{
           {"complete", RotorModel::Complete}, {"rigid", RotorModel::Rigid}}) {
    SCOPED_TRACE("--model " + name);
    const Outcome result = run({"torques", "--model", name, model_path, states});
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.err, "") << "the trajectory is within the limits and has no column for the mimic finger";
    const std::vector<Strings> got = splitCsv(result.out);
    ASSERT_EQ(got.size(), input.size());
    ASSERT_EQ(got[0], expected_header) << "one column per independent coordinate, none for the mimic finger";

    geardyn::Data<double> data(tree);
    Eigen::VectorXd q(9), dq(9), ddq(9);
    double worst = 0;
    for (std::size_t r = 1; r < input.size(); ++r) {
      for (std::size_t k = 0; k < arm.size(); ++k) {
        const int v = tree.coordinates(arm_joints[k]).idx_v;
        q[v] = toDouble(input[r].at(column("q:" + arm[k])));
        dq[v] = toDouble(input[r].at(column("dq:" + arm[k])));
        ddq[v] = toDouble(input[r].at(column("ddq:" + arm[k])));
      }
      // q_finger2 = 1 q_finger1 + 0, and so its rates.
      const int source = tree.coordinates(arm_joints.back()).idx_v, follower = tree.coordinates(mimic).idx_v;
      q[follower] = q[source];
      dq[follower] = dq[source];
      ddq[follower] = ddq[source];
      const Eigen::VectorXd& tau_tree = geardyn::rnea(tree, data, q, dq, ddq, mode);
      ASSERT_EQ(got[r].size(), expected_header.size()) << "row " << r;
      EXPECT_EQ(got[r][0], input[r][0]);
      for (std::size_t k = 0; k < arm.size(); ++k) {
        double expected = tau_tree[tree.coordinates(arm_joints[k]).idx_v];
        if (k + 1 == arm.size()) expected += tau_tree[follower];
        const double error = std::abs(toDouble(got[r][k + 1]) - expected) / std::max(1.0, std::abs(expected));
        worst = std::max(worst, error);
        EXPECT_LE(error, 1e-12) << "row " << r << ", " << arm[k] << ": " << got[r][k + 1] << " vs P^T tau_tree "
                                << expected;
      }
    }
    EXPECT_LE(worst, 1e-12);
  }

  // A column for the mimic finger is ignored, with a warning: the same torques.
  std::string with_mimic;
  for (std::size_t r = 0; r < input.size(); ++r) {
    with_mimic += joined(input[r]) + "," + (r == 0 ? "q:panda_finger_joint2" : "0.5") + "\n";
  }
  const Outcome ignored = run({"torques", model_path, file("with_mimic.csv", with_mimic)});
  ASSERT_EQ(ignored.status, 0) << ignored.err;
  EXPECT_NE(ignored.err.find("column 'q:panda_finger_joint2' is ignored: joint 'panda_finger_joint2' is a mimic joint "
                             "of 'panda_finger_joint1' and follows it"),
            std::string::npos)
      << ignored.err;
  EXPECT_EQ(ignored.out, run({"torques", model_path, states}).out);
}

// The bundled Barrett WAM (docs/models.md): `info` lists the shoulder differential's rows,
// and `torques --motor-torques` on its trajectory writes one tau:<rotor> column per motor
// whose virtual work through Γ (libbarrett's j2mp as rows) is the joint torques that plain
// `torques` writes for the same rows: Γᵀ τ_m = τ.
TEST_F(Cli, BundledWamMotorTorquesDoTheJointTorquesVirtualWork) {
  const std::string model_path = modelPath("wam7"), states = trajectoryPath("wam7");
  const geardyn::Model<double> model = geardyn::urdf::loadFile(model_path);
  ASSERT_EQ(model.nv(), 7);
  ASSERT_EQ(model.rotors().size(), 7u);
  const Outcome info = run({"info", model_path});
  ASSERT_EQ(info.status, 0) << info.err;
  for (const auto& rotor : model.rotors()) {
    if (rotor.coupling.size() < 2) continue;
    EXPECT_NE(info.out.find(rotor.name + " "), std::string::npos) << rotor.name;
    EXPECT_NE(info.out.find(model.jointName(rotor.coupling[0].joint) + ":"), std::string::npos);
  }
  const Outcome joints = run({"torques", model_path, states});
  const Outcome motors = run({"torques", "--motor-torques", model_path, states});
  ASSERT_EQ(joints.status, 0) << joints.err;
  ASSERT_EQ(motors.status, 0) << motors.err;
  const std::vector<Strings> tau = splitCsv(joints.out), tau_m = splitCsv(motors.out);
  ASSERT_EQ(tau.size(), tau_m.size());
  ASSERT_GT(tau.size(), 100u);
  Strings expected_header{"t"};
  for (const auto& rotor : model.rotors()) expected_header.push_back("tau:" + rotor.name);
  ASSERT_EQ(tau_m[0], expected_header);
  const Eigen::MatrixXd gamma = geardyn::couplingMatrix(model);
  double worst = 0;
  for (std::size_t r = 1; r < tau.size(); ++r) {
    Eigen::VectorXd joint_torques(7), motor_torques(7);
    for (int k = 0; k < 7; ++k) {
      joint_torques[k] = toDouble(tau[r].at(k + 1));
      motor_torques[k] = toDouble(tau_m[r].at(k + 1));
    }
    worst = std::max(worst, (gamma.transpose() * motor_torques - joint_torques).cwiseAbs().maxCoeff() /
                                std::max(1.0, joint_torques.cwiseAbs().maxCoeff()));
  }
  EXPECT_LT(worst, 1e-12);
}


TEST_F(Cli, EachOfSeveralErrorsOnALineOfItsOwn) {
  const std::string model = file("two.urdf", R"(<?xml version="1.0"?>
<robot name="r">
  <link name="a"/>
  <joint name="j" type="revolute">
    <parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="x" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="b"><inertial><mass value="-1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
</robot>
)");
  const Outcome result = run({"info", model});
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(result.out, "");
  const Strings got = lines(result.err);
  ASSERT_GE(got.size(), 2u) << result.err;
  for (const std::string& line : got) EXPECT_EQ(line.rfind("geardyn: " + model + ":", 0), 0u) << line;
  EXPECT_NE(result.err.find(model + ":6:"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(model + ":8:"), std::string::npos) << result.err;
}

TEST_F(Cli, SrdfProblems) {
  const std::string missing = (dir_ / "missing.srdf").string();
  expectFailure({"info", "--srdf", missing, modelPath("elbow")}, 1, "geardyn: " + missing + ": cannot open");
  const std::string bad = file("bad.srdf", "<robot><rotor_params><joint name=\"elbow\" gear_ratio=\"2\"/>"
                                           "</rotor_params></robot>\n");
  expectFailure({"torques", "--srdf", bad, modelPath("elbow"), trajectoryPath("elbow")}, 1,
                "geardyn: " + bad + ":1: <rotor_params> joint 'elbow' has no mass attribute");
  expectFailure({"info", modelPath("elbow"), "--srdf"}, 2, "info: --srdf needs a value: FILE");
  expectFailure({"info", "--srdf", "", modelPath("elbow")}, 2, "info: --srdf: the file name is empty");
}

// ---- joint limits ----------------------------------------------------------------------

TEST_F(Cli, RowsOutsideTheLimitsOneWarningAtTheEnd) {
  const std::string model = modelPath("elbow");
  const std::string header = joined(kElbowColumns) + "\n";
  const std::string inside = "0,0.1,0.2,0.3,1,2,3,-1,-2,-3\n";
  // Line 3: elbow's q beyond 2.61799; line 4: shoulder_yaw's dq beyond 3; line 6: both.
  const std::string states = file("limits.csv", header + inside + "1,0.1,0.2,2.7,1,2,3,-1,-2,-3\n" +
                                                    "2,0.1,0.2,0.3,-3.5,2,3,-1,-2,-3\n" + inside +
                                                    "4,0.1,-0.9,0.3,1,2,-4,-1,-2,-3\n");
  const Outcome result = run({"torques", model, states});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err, "geardyn: warning: " + states +
                            ": 3 of 5 rows are outside the joint limits (the torques are computed all the same); the "
                            "first: line 3, joint 'elbow', q = 2.7 outside [-2.61799, 2.61799] rad\n");
  expectTorques(geardyn::urdf::loadFile(model), RotorModel::Complete, states, result.out);

  const Outcome velocity = run({"torques", model, "-"}, file("velocity.csv", header + "2,0.1,0.2,0.3,-3.5,2,3,-1,-2,-3\n"));
  ASSERT_EQ(velocity.status, 0) << velocity.err;
  EXPECT_EQ(velocity.err, "geardyn: warning: <stdin>: 1 of 1 row is outside the joint limits (the torques are computed "
                          "all the same); the first: line 2, joint 'shoulder_yaw', dq = -3.5 beyond +-3 rad/s\n");

  // --joints: the rows are checked on the joints read, a held joint once at the start (j1
  // held at 0 is outside [0.5, 1.5]); j2 is continuous: no position limit, no velocity limit.
  const std::string arm = file("arm.urdf", twoJointArm());
  const std::string j2 = file("j2.csv", "q:j2,dq:j2,ddq:j2\n100,-50,1\n-100,50,1\n");
  const Outcome held = run({"torques", "--joints", "j2", arm, j2});
  ASSERT_EQ(held.status, 0) << held.err;
  EXPECT_EQ(held.err, "geardyn: warning: --joints: joint 'j1', not in --joints, is held at 0, outside its limits "
                      "[0.5, 1.5] rad (--hold j1=VALUE holds it elsewhere)\n");
  const Outcome at_limit = run({"torques", "--joints", "j2", "--hold", "j1=1.5", arm, j2});
  ASSERT_EQ(at_limit.status, 0) << at_limit.err;
  EXPECT_EQ(at_limit.err, "");
}

TEST_F(Cli, LimitWithoutLowerAndUpperIsNoPositionRange) {
  // <limit velocity effort/>: no position limits (the loader warns; urdfdom would read 0, 0).
  std::string urdf = twoJointArm();
  const std::string limit = "<limit lower=\"0.5\" upper=\"1.5\" velocity=\"2\" effort=\"10\"/>";
  urdf.replace(urdf.find(limit), limit.size(), "<limit velocity=\"2\" effort=\"10\"/>");
  const std::string model = file("arm0.urdf", urdf);
  const Outcome result = run({"torques", model, "-"}, file("q.csv", "q:j1,q:j2,dq:j1,dq:j2,ddq:j1,ddq:j2\n2,0,1.5,0,0,0\n"));
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err.find("warning:"), result.err.rfind("warning:")) << result.err;  // one warning, the loader's
  EXPECT_NE(result.err.find("joint 'j1': <limit> has neither lower nor upper: taken as no position limit"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(run({"template", model}).out, "t,q:j1,q:j2,dq:j1,dq:j2,ddq:j1,ddq:j2\n0,0,0,0,0,0,0\n");
  EXPECT_NE(run({"info", model}).out.find("  1  j1     [-3.14159, 3.14159] rad  +-2 rad/s"), std::string::npos);
  const Outcome fast = run({"torques", model, "-"}, file("dq.csv", "q:j1,q:j2,dq:j1,dq:j2,ddq:j1,ddq:j2\n2,0,-2.5,0,0,0\n"));
  EXPECT_NE(fast.err.find("line 2, joint 'j1', dq = -2.5 beyond +-2 rad/s"), std::string::npos) << fast.err;
}

// ---- info: <dynamics> and group states -------------------------------------------------

TEST_F(Cli, InfoListsDynamicsAndSaysTheyAreNotInTau) {
  const Outcome result = run({"info", file("arm.urdf", twoJointArm())});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_NE(result.out.find("Joint friction (<dynamics> of the URDF)"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("They are not part of tau"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("add them yourself if you need them"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("  #  joint  damping  friction\n  2  j2     0.7      0.25\n"), std::string::npos)
      << result.out;
  EXPECT_EQ(run({"info", modelPath("elbow")}).out.find("Joint friction"), std::string::npos)
      << "no section without <dynamics>";
}

TEST_F(Cli, InfoListsTheGroupStatesOfTheSrdf) {
  const std::string srdf = file("elbow.srdf", srdfWithRotor("elbow", 0.0002, -53.71));
  const Outcome result = run({"info", "--srdf", srdf, modelPath("elbow")});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("Group states of " + srdf + ":\nhow many moving joints each sets"), std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("`geardyn torques --joints ... --hold NAME` holds the joints"), std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("  name  group  sets      ignores\n"
                            "  home  arm    3 joints  root_joint\n"
                            "  bent  arm    1 joint   -\n"),
            std::string::npos)
      << result.out;
  const std::string empty = file("empty.srdf", "<robot name=\"elbow\"/>\n");
  EXPECT_NE(run({"info", "--srdf", empty, modelPath("elbow")}).out.find("Group states of " + empty + ": none.\n"),
            std::string::npos);
  EXPECT_EQ(run({"info", modelPath("elbow")}).out.find("Group states"), std::string::npos);
}

// ---- a floating base: --floating-base, free-flyer columns -------------------------------

/// The Mini Cheetah (its thigh inertias violate the triangle inequality: 4 warnings) with or
/// without --floating-base, as the library loads it.
geardyn::Model<double> loadMiniCheetah(bool floating_base, geardyn::urdf::LoadReport* report = nullptr) {
  geardyn::urdf::LoadOptions options;
  options.floating_base = floating_base;
  geardyn::urdf::LoadReport ignored;
  return geardyn::urdf::loadFile(modelPath("mini_cheetah"), options, report ? report : &ignored);
}

/// The names of joint i's columns with `prefix` ("q:", "dq:", "ddq:", "tau:"), written out
/// here independently of the tool: a free-flyer J has q:J.x ... q:J.qw, dq:J.vx ... dq:J.wz
/// (ddq: the same) and tau:J.fx ... tau:J.nz.
Strings columnNames(const geardyn::Model<double>& model, int i, const std::string& prefix) {
  const std::string& name = model.jointName(i);
  if (model.jointType(i) != geardyn::JointType::FreeFlyer) return {prefix + name};
  const Strings suffixes = prefix == "q:"     ? Strings{"x", "y", "z", "qx", "qy", "qz", "qw"}
                           : prefix == "tau:" ? Strings{"fx", "fy", "fz", "nx", "ny", "nz"}
                                              : Strings{"vx", "vy", "vz", "wx", "wy", "wz"};
  Strings names;
  for (const std::string& suffix : suffixes) names.push_back(prefix + name + "." + suffix);
  return names;
}

/// Checks that `output` (the tool's CSV) has the header t (if `states` has it), then the
/// tau: columns of every joint in model order, and for each row of `states` its t and the
/// torques rnea gives on `model` at the row's q, dq, ddq (matched by column name; a
/// free-flyer's coordinates at coordinates(i)), each within 1e-12 relative. Joints not in
/// `read` (all if empty) are at the neutral configuration, at rest.
void expectTorquesByName(const geardyn::Model<double>& model, const std::string& states, const std::string& output,
                         const std::vector<int>& read = {}) {
  const std::vector<Strings> input = splitCsv(readFile(states));
  const std::vector<Strings> got = splitCsv(output);
  ASSERT_FALSE(input.empty());
  ASSERT_EQ(got.size(), input.size()) << "one output row per input row, after the header";
  const Strings& header = input[0];
  const auto column = [&header](const std::string& name) {
    const auto found = std::find(header.begin(), header.end(), name);
    EXPECT_NE(found, header.end()) << "no column " << name;
    return static_cast<std::size_t>(found - header.begin());
  };
  const bool time = std::find(header.begin(), header.end(), "t") != header.end();
  Strings expected_header;
  if (time) expected_header.push_back("t");
  for (int i = 1; i <= model.jointCount(); ++i) {
    for (const std::string& name : columnNames(model, i, "tau:")) expected_header.push_back(name);
  }
  ASSERT_EQ(got[0], expected_header);

  geardyn::Data<double> data(model);
  for (std::size_t r = 1; r < input.size(); ++r) {
    Eigen::VectorXd q = geardyn::neutral(model), dq = Eigen::VectorXd::Zero(model.nv()), ddq = dq;
    for (int i = 1; i <= model.jointCount(); ++i) {
      if (!read.empty() && std::find(read.begin(), read.end(), i) == read.end()) continue;
      const geardyn::JointCoordinates& c = model.coordinates(i);
      const Strings qs = columnNames(model, i, "q:"), dqs = columnNames(model, i, "dq:"),
                    ddqs = columnNames(model, i, "ddq:");
      ASSERT_EQ(static_cast<int>(qs.size()), c.nq);
      ASSERT_EQ(static_cast<int>(dqs.size()), c.nv);
      for (int k = 0; k < c.nq; ++k) q[c.idx_q + k] = toDouble(input[r].at(column(qs[k])));
      for (int k = 0; k < c.nv; ++k) {
        dq[c.idx_v + k] = toDouble(input[r].at(column(dqs[k])));
        ddq[c.idx_v + k] = toDouble(input[r].at(column(ddqs[k])));
      }
    }
    const Eigen::VectorXd& tau = geardyn::rnea(model, data, q, dq, ddq, RotorModel::Complete);
    ASSERT_EQ(got[r].size(), expected_header.size()) << "row " << r;
    if (time) {
      EXPECT_EQ(got[r][0], input[r][column("t")]) << "row " << r;
    }
    for (int j = 0; j < model.nv(); ++j) {
      const double value = toDouble(got[r][(time ? 1 : 0) + j]);
      EXPECT_LE(std::abs(value - tau[j]), 1e-12 * std::abs(tau[j]))
          << "row " << r << ", " << expected_header[(time ? 1 : 0) + j] << ": " << value << ", rnea " << tau[j];
    }
  }
}

/// The line of `text` that starts with `start`, or "" if none does.
std::string lineStarting(const std::string& text, const std::string& start) {
  for (const std::string& line : lines(text)) {
    if (line.rfind(start, 0) == 0) return line;
  }
  return "";
}

/// `line`'s words (separated by spaces).
Strings words(const std::string& line) {
  Strings out;
  std::istringstream in(line);
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

TEST_F(Cli, FloatingBaseTorquesEqualRneaOnTheFloatingModel) {
  const geardyn::Model<double> model = loadMiniCheetah(true);
  ASSERT_TRUE(model.hasFloatingBase());
  ASSERT_EQ(model.jointName(1), "root_joint");
  const std::string states = trajectoryPath("mini_cheetah");
  const Outcome result = run({"torques", "--floating-base", modelPath("mini_cheetah"), states});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 4) << "the loader's 4 thigh warnings\n"
                                                                        << result.err;
  EXPECT_EQ(result.err.find("outside the joint limits"), std::string::npos) << result.err;
  expectTorquesByName(model, states, result.out);
  EXPECT_EQ(lines(result.out).at(0).rfind("t,tau:root_joint.fx,tau:root_joint.fy,tau:root_joint.fz,"
                                          "tau:root_joint.nx,tau:root_joint.ny,tau:root_joint.nz,tau:FR_abad_joint,",
                                          0),
            0u);
  // The free-flyer carries the robot's weight: not the fixed-base torques.
  const Outcome fixed = run({"torques", modelPath("mini_cheetah"), states});
  ASSERT_EQ(fixed.status, 0) << fixed.err;
  EXPECT_EQ(lines(fixed.out).at(0).find("root_joint"), std::string::npos) << "its columns are ignored without it";
}

TEST_F(Cli, FloatingBaseQuaternionNormMustBeOne) {
  const std::string model_path = modelPath("mini_cheetah");
  const std::vector<Strings> trajectory = splitCsv(readFile(trajectoryPath("mini_cheetah")));
  const Strings& header = trajectory[0];
  const std::size_t qw =
      static_cast<std::size_t>(std::find(header.begin(), header.end(), "q:root_joint.qw") - header.begin());
  ASSERT_LT(qw, header.size());
  // Rows 1-6 of the trajectory (lines 2-7), the quaternion of line 7 scaled by `scale`.
  const auto scaled = [&](double scale) {
    std::string text = joined(header) + "\n";
    for (std::size_t r = 1; r <= 6; ++r) {
      Strings row = trajectory[r];
      if (r == 6) {
        for (std::size_t c = qw - 3; c <= qw; ++c) {
          char cell[32];
          std::snprintf(cell, sizeof cell, "%.17g", toDouble(row[c]) * scale);
          row[c] = cell;
        }
      }
      text += joined(row) + "\n";
    }
    return text;
  };
  const std::string bad = file("STATES.csv", scaled(1.2));
  expectFailureAfterRows({"torques", "--floating-base", model_path, bad},
                         "geardyn: " + bad + ":7: joint 'root_joint': the quaternion (qx, qy, qz, qw) has norm 1.2, "
                                             "not 1 (off by more than 1e-6)",
                         5);
  expectFailureAfterRows({"torques", "--floating-base", model_path, "-"},
                         "geardyn: <stdin>:7: joint 'root_joint': the quaternion", 5, bad);
  expectFailureAfterRows({"torques", "--floating-base", model_path, file("off.csv", scaled(1 - 2e-6))},
                         ":7: joint 'root_joint': the quaternion (qx, qy, qz, qw) has norm 0.999998", 5);
  // Within 1e-6 of 1 it is used as given: the library normalises it.
  const std::string near = file("near.csv", scaled(1 + 5e-7));
  const Outcome result = run({"torques", "--floating-base", model_path, near});
  ASSERT_EQ(result.status, 0) << result.err;
  expectTorquesByName(loadMiniCheetah(true), near, result.out);
}

TEST_F(Cli, FloatingBaseTemplatePipedIntoTorques) {
  const std::string model_path = modelPath("mini_cheetah");
  const geardyn::Model<double> model = loadMiniCheetah(true);
  const Outcome states = run({"template", "--floating-base", model_path});
  ASSERT_EQ(states.status, 0) << states.err;
  Strings header{"t"}, row{"0"};
  const Eigen::VectorXd neutral = geardyn::neutral(model);
  for (const char* prefix : {"q:", "dq:", "ddq:"}) {
    for (int i = 1; i <= model.jointCount(); ++i) {
      const Strings names = columnNames(model, i, prefix);
      for (std::size_t k = 0; k < names.size(); ++k) {
        header.push_back(names[k]);
        const bool position = std::string(prefix) == "q:";
        row.push_back(position && neutral[model.coordinates(i).idx_q + static_cast<int>(k)] == 1 ? "1" : "0");
      }
    }
  }
  EXPECT_EQ(states.out, joined(header) + "\n" + joined(row) + "\n");
  EXPECT_EQ(lines(states.out).at(1).substr(0, 16), "0,0,0,0,0,0,0,1,") << "the free-flyer at the neutral pose";

  const std::string path = file("template.csv", states.out);
  const Outcome result = run({"torques", "--floating-base", model_path, "-"}, path);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err.find("outside"), std::string::npos) << result.err;
  expectTorquesByName(model, path, result.out);

  const fs::path piped = dir_ / "piped";
  const std::string command = shellQuoted(GEARDYN_CLI) + " template --floating-base " + shellQuoted(model_path) +
                              " 2>/dev/null | " + shellQuoted(GEARDYN_CLI) + " torques " + shellQuoted(model_path) +
                              " --floating-base - 2>/dev/null >" + shellQuoted(piped.string());
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_EQ(readFile(piped), result.out);
}

TEST_F(Cli, FloatingBaseJointsAndHold) {
  const std::string model_path = modelPath("mini_cheetah");
  const geardyn::Model<double> model = loadMiniCheetah(true);
  const int knee = model.jointIndex("FR_knee_joint"), hip = model.jointIndex("FR_hip_joint");
  const std::string states = file("knee.csv", "t,q:FR_knee_joint,dq:FR_knee_joint,ddq:FR_knee_joint\n"
                                              "0,1.2,3,-4\n1,0.4,-2,7\n");
  // The free-flyer not in --joints: at the neutral pose, at rest.
  const Outcome result = run({"torques", "--floating-base", "--joints", "FR_knee_joint", model_path, states});
  ASSERT_EQ(result.status, 0) << result.err;
  expectTorquesByName(model, states, result.out, {knee});

  // --hold of the other joints at their indices in q (after the free-flyer's seven).
  const Outcome held = run({"torques", "--floating-base", "--joints", "FR_knee_joint", "--hold", "FR_hip_joint=-0.5",
                            model_path, states});
  ASSERT_EQ(held.status, 0) << held.err;
  geardyn::Data<double> data(model);
  Eigen::VectorXd q = geardyn::neutral(model), dq = Eigen::VectorXd::Zero(model.nv()), ddq = dq;
  q[model.coordinates(hip).idx_q] = -0.5;
  q[model.coordinates(knee).idx_q] = 1.2;
  dq[model.coordinates(knee).idx_v] = 3;
  ddq[model.coordinates(knee).idx_v] = -4;
  const Eigen::VectorXd tau = geardyn::rnea(model, data, q, dq, ddq, RotorModel::Complete);
  const Strings first = splitCsv(held.out).at(1);
  ASSERT_EQ(first.size(), 1u + model.nv());
  for (int j = 0; j < model.nv(); ++j) {
    EXPECT_LE(std::abs(toDouble(first[1 + j]) - tau[j]), 1e-12 * std::abs(tau[j])) << j;
  }

  // The free-flyer in --joints: its columns are read, the other joints held.
  const Outcome with_root = run({"template", "--floating-base", "--joints", "root_joint,FR_knee_joint", model_path});
  ASSERT_EQ(with_root.status, 0) << with_root.err;
  EXPECT_EQ(lines(with_root.out).at(0),
            "t,q:root_joint.x,q:root_joint.y,q:root_joint.z,q:root_joint.qx,q:root_joint.qy,q:root_joint.qz,"
            "q:root_joint.qw,q:FR_knee_joint,dq:root_joint.vx,dq:root_joint.vy,dq:root_joint.vz,dq:root_joint.wx,"
            "dq:root_joint.wy,dq:root_joint.wz,dq:FR_knee_joint,ddq:root_joint.vx,ddq:root_joint.vy,"
            "ddq:root_joint.vz,ddq:root_joint.wx,ddq:root_joint.wy,ddq:root_joint.wz,ddq:FR_knee_joint");
  const std::string trajectory = trajectoryPath("mini_cheetah");
  const Outcome root_read =
      run({"torques", "--floating-base", "--joints", "root_joint,FR_knee_joint", model_path, trajectory});
  ASSERT_EQ(root_read.status, 0) << root_read.err;
  expectTorquesByName(model, trajectory, root_read.out, {1, knee});

  // A single value cannot set a pose.
  expectFailure({"torques", "--floating-base", "--joints", "FR_knee_joint", "--hold", "root_joint=1", model_path, states},
                2, "geardyn: torques: --hold: joint 'root_joint' is a free-flyer: one value cannot set its pose");
  expectFailure({"torques", "--floating-base", "--joints", "root_joint", "--hold", "root_joint=0", model_path, states},
                2, "--hold: joint 'root_joint' is a free-flyer");
  expectFailure({"torques", "--joints", "root_joint", model_path, states}, 2,
                "torques: --joints: 'root_joint' is not a moving joint of " + model_path);

  // An SRDF group state that sets the free-flyer: ignored, with a warning.
  const std::string srdf = file("cheetah.srdf", "<robot name=\"mini_cheetah\"><group_state name=\"stand\" group=\"all\">"
                                                "<joint name=\"root_joint\" value=\"0 0 0.3 0 0 0 1\"/>"
                                                "<joint name=\"FR_hip_joint\" value=\"-0.5\"/>"
                                                "</group_state></robot>\n");
  const Outcome stand = run({"torques", "--floating-base", "--srdf", srdf, "--joints", "FR_knee_joint", "--hold",
                             "stand", model_path, states});
  ASSERT_EQ(stand.status, 0) << stand.err;
  EXPECT_NE(stand.err.find("geardyn: warning: " + srdf + ": group state 'stand' sets the free-flyer 'root_joint': "
                                                         "ignored"),
            std::string::npos)
      << stand.err;
  EXPECT_EQ(stand.out, held.out) << "FR_hip_joint held at -0.5, the free-flyer at the neutral pose";
}

TEST_F(Cli, FloatingBaseInfo) {
  const geardyn::Model<double> model = loadMiniCheetah(true);
  const Outcome result = run({"info", "--floating-base", modelPath("mini_cheetah")});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 4) << result.err;
  const Strings out = lines(result.out);
  ASSERT_GE(out.size(), 2u);
  EXPECT_EQ(out[0], "Model " + modelPath("mini_cheetah") + ": 13 moving joints (nq = 19 coordinates, nv = 18 "
                    "velocities), gravity [0, 0, -9.81] m/s^2 in the world frame (link 'universe')");
  EXPECT_EQ(out[1], "floating base: free-flyer 'root_joint' from 'universe' to link 'trunk'");
  EXPECT_EQ(result.out.find("fixed"), std::string::npos) << result.out;
  for (const char* text : {"q:root_joint.x ... q:root_joint.qw", "dq:root_joint.vx ... dq:root_joint.wz",
                           "tau:root_joint.fx ... tau:root_joint.nz"}) {
    EXPECT_NE(result.out.find(text), std::string::npos) << text;
  }
  // The joints table: the free-flyer from the world link, without limits; no rotor.
  EXPECT_EQ(words(lineStarting(result.out, "  1   root_joint ")),
            (Strings{"1", "root_joint", "free-flyer", "universe", "-", "-", "-", "-"}));
  EXPECT_EQ(words(lineStarting(result.out, "  -   no rotor  ")), (Strings{"-", "no", "rotor", "root_joint"}));
  EXPECT_EQ(words(lineStarting(result.out, "  1   trunk ")).at(1), "trunk") << "link 1 is the trunk";
  // The comparison: one row per torque coordinate of the free-flyer, then the legs.
  const Strings fx = words(lineStarting(result.out, "  1   root_joint.fx "));
  ASSERT_EQ(fx.size(), 12u) << joined(fx);
  EXPECT_EQ(Strings(fx.begin(), fx.begin() + 9),
            (Strings{"1", "root_joint.fx", "[-1,", "1]", "m", "+-2", "m/s", "+-10", "m/s^2"}));
  const Strings nz = words(lineStarting(result.out, "  1   root_joint.nz "));
  ASSERT_EQ(nz.size(), 11u) << joined(nz);
  EXPECT_EQ(Strings(nz.begin(), nz.begin() + 8),
            (Strings{"1", "root_joint.nz", "random", "rotation", "+-2", "rad/s", "+-10", "rad/s^2"}));
  std::size_t at = result.out.find("max|tau_complete - tau_usual|");
  ASSERT_NE(at, std::string::npos);
  for (const char* row : {"root_joint.fx", "root_joint.fy", "root_joint.fz", "root_joint.nx", "root_joint.ny",
                          "root_joint.nz", "FR_abad_joint", "FR_hip_joint", "HL_knee_joint"}) {
    at = result.out.find(" " + std::string(row) + " ", at);
    ASSERT_NE(at, std::string::npos) << row;
  }
  // The linear momentum does not see the rotors' spin: the two models agree on the force.
  EXPECT_LE(toDouble(fx.at(9)), 1e-9 * toDouble(fx.at(10))) << joined(fx);
  EXPECT_EQ(run({"info", "--floating-base", modelPath("mini_cheetah")}).out, result.out) << "reproducible";
}

TEST_F(Cli, FixedBaseInfoSaysWhereTheModelIsFixed) {
  geardyn::urdf::LoadReport report;
  loadMiniCheetah(false, &report);
  ASSERT_GT(report.fixed_root_mass, 0);
  char mass[32];
  std::snprintf(mass, sizeof mass, "%.6g", report.fixed_root_mass);
  EXPECT_EQ(std::string(mass), "3.3") << "the trunk's URDF mass";
  const Outcome result = run({"info", modelPath("mini_cheetah")});
  ASSERT_EQ(result.status, 0) << result.err;
  const Strings out = lines(result.out);
  ASSERT_GE(out.size(), 3u);
  EXPECT_EQ(out[0], "Model " + modelPath("mini_cheetah") + ": 12 moving joints, fixed base: link 'trunk', gravity "
                    "[0, 0, -9.81] m/s^2 in the base frame");
  const std::string said = out[1] + " " + out[2];
  EXPECT_EQ(said.rfind("The model is fixed at link 'trunk': its " + std::string(mass) + " kg", 0), 0u) << said;
  EXPECT_NE(said.find("do not move"), std::string::npos) << said;
  EXPECT_NE(said.find("--floating-base puts it on a free-flyer joint, free to move"), std::string::npos) << said;

  // A root link without mass: no such line (the bundled arms).
  for (const char* robot : {"elbow", "puma560"}) {
    const Outcome arm = run({"info", modelPath(robot)});
    EXPECT_EQ(arm.out.find("The model is fixed"), std::string::npos) << robot;
    EXPECT_NE(lines(arm.out).at(0).find("moving joints, fixed base: link '"), std::string::npos) << robot;
  }
}

TEST_F(Cli, FixedBaseInfoOfTheElbowIsUnchanged) {
  // The comparison of docs/cli.md: the same random draws in the same order as before the
  // floating base (one value per joint for q, then dq, then ddq).
  const Outcome result = run({"info", modelPath("elbow")});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(lines(result.out).at(0), "Model " + modelPath("elbow") + ": 3 moving joints, fixed base: link 'base', "
                                                                     "gravity [0, 0, -9.81] m/s^2 in the base frame");
  EXPECT_EQ(lines(result.out).at(1), "");
  for (const char* row :
       {"  1  shoulder_yaw    [-2.79253, 2.79253] rad   +-3 rad/s  +-10 rad/s^2  0.311069                       "
        "43.9693            0.707%\n",
        "  2  shoulder_pitch  [-0.785398, 3.92699] rad  +-3 rad/s  +-10 rad/s^2  0.253919                       "
        "121.707            0.209%\n",
        "  3  elbow           [-2.61799, 2.61799] rad   +-3 rad/s  +-10 rad/s^2  0.112324                       "
        "21.3911            0.525%\n"}) {
    EXPECT_NE(result.out.find(row), std::string::npos) << row << result.out;
  }
  EXPECT_EQ(result.out.find("free-flyer"), std::string::npos);
}

// The rotors table: one line per rotor with its coupling row, one per joint without a rotor.
TEST_F(Cli, InfoListsEachRotorWithItsCouplingRow) {
  const std::string wrist = R"(  <transmission name="wrist">
    <joint name="j1"/><joint name="j2"/>
    <actuator name="pitch_motor">
      <geardyn:rotor xmlns:geardyn="https://github.com/geardyn/geardyn" coupling="j1:9.7 j2:-9.7"
                     axial_inertia="1e-4" link="base" xyz="0 0 0.1" axis="0 0 1"/>
    </actuator>
  </transmission>
)";
  const Outcome result = run({"info", file("wrist.urdf", twoJointArm(wrist))});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_EQ(words(lineStarting(result.out, "  1  pitch_motor ")),
            (Strings{"1", "pitch_motor", "j1:9.7", "j2:-9.7", "0.0001", "0", "0", "base", "[0,", "0,", "0.1]", "[0,",
                     "0,", "1]", "in", "link"}));
  EXPECT_EQ(result.out.find("no rotor"), std::string::npos) << result.out;
  const Outcome bare = run({"info", file("arm.urdf", twoJointArm())});
  EXPECT_NE(bare.out.find("\n  -  no rotor  j1\n  -  no rotor  j2\n"), std::string::npos) << bare.out;
}

// ---- coupled transmissions: --motor-torques, the diagonal-only armature of info ------

/// A differential on twoJointArm's j1 and j2: rotor 'motor_a' with the row
/// θ_a = 10 q1 + 5 q2 and I_m = 4e-4, 'motor_b' with θ_b = 4 q1 − 8 q2 and I_m = 1e-4, both
/// on l1 (their rows, `row_a` and `row_b`, and inertias may be replaced).
std::string differential(const std::string& row_a = "j1:10 j2:5", const std::string& row_b = "j1:4 j2:-8",
                         const std::string& inertia_b = "1e-4") {
  return twoJointArm(R"(  <transmission name="wrist">
    <joint name="j1"/><joint name="j2"/>
    <actuator name="motor_a">
      <geardyn:rotor xmlns:geardyn="https://github.com/geardyn/geardyn" coupling=")" + row_a + R"("
                     axial_inertia="4e-4" link="l1" xyz="0 0 0.1" axis="0 0 1"/>
    </actuator>
    <actuator name="motor_b">
      <geardyn:rotor xmlns:geardyn="https://github.com/geardyn/geardyn" coupling=")" + row_b + R"("
                     axial_inertia=")" + inertia_b + R"(" link="l1" xyz="0 0 0.1" axis="0 1 0"/>
    </actuator>
  </transmission>
)");
}

TEST_F(Cli, MotorTorquesOfADifferentialSolveGammaTransposed) {
  const std::string model = file("differential.urdf", differential());
  const std::string states = file("states.csv", "t,q:j1,q:j2,dq:j1,dq:j2,ddq:j1,ddq:j2\n"
                                                "0,1,0.3,0.5,-1,2,-3\n"
                                                "0.1,0.7,-0.2,1.5,0.4,-1,4\n"
                                                "0.2,1.2,2.5,-1.8,1.1,7,0.5\n");
  for (const char* mode : {"complete", "approximate"}) {
    const Outcome joints = run({"torques", "--model", mode, model, states});
    const Outcome motors = run({"torques", "--model", mode, "--motor-torques", model, states});
    ASSERT_EQ(joints.status, 0) << joints.err;
    ASSERT_EQ(motors.status, 0) << motors.err;
    EXPECT_EQ(motors.err, "");
    const std::vector<Strings> tau = splitCsv(joints.out), tau_m = splitCsv(motors.out);
    ASSERT_EQ(tau.size(), 4u);
    ASSERT_EQ(tau_m.size(), 4u);
    EXPECT_EQ(tau[0], (Strings{"t", "tau:j1", "tau:j2"}));
    EXPECT_EQ(tau_m[0], (Strings{"t", "tau:motor_a", "tau:motor_b"})) << "the motors' columns instead of the joints'";
    // Γ = [10 5; 4 -8] (rows: motor_a, motor_b; columns: j1, j2), and Γᵀ τ_m = τ reads
    //   10 τ_a + 4 τ_b = τ_1,   5 τ_a − 8 τ_b = τ_2.
    // det Γᵀ = 10·(−8) − 4·5 = −100, so by Cramer's rule
    //   τ_a = (−8 τ_1 − 4 τ_2) / −100 = (8 τ_1 + 4 τ_2) / 100,
    //   τ_b = (10 τ_2 − 5 τ_1) / −100 = (5 τ_1 − 10 τ_2) / 100.
    // (Check: 10 (8 τ_1 + 4 τ_2) + 4 (5 τ_1 − 10 τ_2) = 100 τ_1.) A Γ that is not symmetric:
    // solving Γ τ_m = τ instead would give other numbers.
    for (std::size_t r = 1; r < tau.size(); ++r) {
      ASSERT_EQ(tau_m[r].size(), 3u) << "row " << r;
      EXPECT_EQ(tau_m[r][0], tau[r][0]) << "t is copied";
      const double tau1 = toDouble(tau[r][1]), tau2 = toDouble(tau[r][2]);
      const double scale = 1e-13 * (std::abs(tau1) + std::abs(tau2));
      EXPECT_NEAR(toDouble(tau_m[r][1]), (8 * tau1 + 4 * tau2) / 100, scale) << mode << " row " << r;
      EXPECT_NEAR(toDouble(tau_m[r][2]), (5 * tau1 - 10 * tau2) / 100, scale) << mode << " row " << r;
    }
  }
}

TEST_F(Cli, MotorTorquesRefuseAJointWithoutMotorAndASingularGamma) {
  const std::string states = file("states.csv", "q:j1,q:j2,dq:j1,dq:j2,ddq:j1,ddq:j2\n1,0.3,0.5,-1,2,-3\n");
  // Both rotors on j1 alone (motors in parallel): nothing drives j2.
  expectFailure({"torques", "--motor-torques", file("parallel.urdf", differential("j1:10", "j1:4")), states}, 1,
                "geardyn: " + (dir_ / "parallel.urdf").string() +
                    ": --motor-torques: joint 2 ('j2') has no motor: no rotor's coupling row reaches it");
  // Proportional rows: Γ = [10 5; 4 2] has rank 1, and τ_1 − 2 τ_2 = 0 whatever τ_m.
  expectFailure({"torques", "--motor-torques", file("singular.urdf", differential("j1:10 j2:5", "j1:4 j2:2")), states},
                1,
                "geardyn: " + (dir_ / "singular.urdf").string() +
                    ": --motor-torques: Γ is singular: the 2 rotors' rows have rank 1 over the 2 actuated joints, "
                    "and the motors cannot set the torques of joints 1 ('j1'), 2 ('j2') independently");
  // The error comes before anything is read: even from a states file that does not exist.
  expectFailure({"torques", "--motor-torques", file("bare.urdf", twoJointArm()), "missing.csv"}, 1,
                "--motor-torques: joints 1 ('j1'), 2 ('j2') have no motor");
  // Without the option, the same models give joint torques.
  EXPECT_EQ(run({"torques", (dir_ / "singular.urdf").string(), states}).status, 0);
}

TEST_F(Cli, MotorTorquesWithAFloatingBaseKeepTheFreeFlyersColumns) {
  // The Mini Cheetah: one gear per leg joint, so τ_m = τ_j / k_r for its rotor's row
  // {j: k_r}; the trunk's wrench, which no motor gives, stays as it is.
  const geardyn::Model<double> model = loadMiniCheetah(true);
  const Outcome joints = run({"torques", "--floating-base", modelPath("mini_cheetah"), trajectoryPath("mini_cheetah")});
  const Outcome motors = run({"torques", "--floating-base", "--motor-torques", modelPath("mini_cheetah"),
                              trajectoryPath("mini_cheetah")});
  ASSERT_EQ(joints.status, 0) << joints.err;
  ASSERT_EQ(motors.status, 0) << motors.err;
  const std::vector<Strings> tau = splitCsv(joints.out), tau_m = splitCsv(motors.out);
  ASSERT_EQ(tau_m.size(), tau.size());
  Strings header{"t"};
  for (const std::string& column : columnNames(model, 1, "tau:")) header.push_back(column);
  for (const geardyn::Rotor<double>& rotor : model.rotors()) header.push_back("tau:" + rotor.name);
  ASSERT_EQ(tau_m[0], header);
  ASSERT_EQ(model.rotors().size(), 12u);
  for (std::size_t r = 1; r < tau.size(); ++r) {
    ASSERT_EQ(tau_m[r].size(), header.size()) << "row " << r;
    for (std::size_t k = 0; k <= 6; ++k) EXPECT_EQ(tau_m[r][k], tau[r][k]) << "row " << r << ", " << header[k];
    for (std::size_t m = 0; m < model.rotors().size(); ++m) {
      const geardyn::Rotor<double>& rotor = model.rotors()[m];
      ASSERT_EQ(rotor.coupling.size(), 1u);
      const std::size_t joint_column = 1 + static_cast<std::size_t>(model.coordinates(rotor.coupling[0].joint).idx_v);
      ASSERT_EQ(tau[0][joint_column], "tau:" + model.jointName(rotor.coupling[0].joint));
      const double expected = toDouble(tau[r][joint_column]) / rotor.coupling[0].ratio;
      EXPECT_NEAR(toDouble(tau_m[r][7 + m]), expected, 1e-14 * std::abs(toDouble(tau[r][joint_column])))
          << "row " << r << ", " << rotor.name;
    }
  }
}

/// The words of the info comparison row of joint `number` ("1") named `joint`.
Strings comparisonRow(const std::string& info, const std::string& number, const std::string& joint) {
  const std::string start = "  " + number + "  " + joint + " ";
  const std::size_t heading = info.find("max|tau_complete - tau_usual|");
  return heading == std::string::npos ? Strings{} : words(lineStarting(info.substr(heading), start));
}

TEST_F(Cli, InfoComparesTheDiagonalOnlyArmatureWhereRowsCouple) {
  // The derivation of docs/cli.md, checked on the library: in the usual model the rotor
  // spin adds exactly A q̈ to τ, A = Γᵀ diag(I_m) Γ, so a model whose rotors give only A's
  // diagonal (here: one rotor per joint, gear ratio 1, I_m = A_jj, massless and in the
  // link as the differential's, so that no rigid body changes) has τ = τ_usual − O q̈,
  // O the off-diagonal part of A. For the rows (10, 5) with 4e-4, (4, −8) with 1e-4:
  //   A_11 = 4e-4·100 + 1e-4·16 = 0.0416,  A_22 = 4e-4·25 + 1e-4·64 = 0.0164,
  //   A_12 = 4e-4·50 − 1e-4·32 = 0.0168.
  const std::string coupled = file("differential.urdf", differential());
  const std::string peer = file("peer.urdf", twoJointArm(R"(  <transmission name="t1"><joint name="j1"/>
    <actuator name="m1"><geardyn:rotor xmlns:geardyn="https://github.com/geardyn/geardyn" axial_inertia="0.0416"/></actuator>
  </transmission>
  <transmission name="t2"><joint name="j2"/>
    <actuator name="m2"><geardyn:rotor xmlns:geardyn="https://github.com/geardyn/geardyn" axial_inertia="0.0164"/></actuator>
  </transmission>
)"));
  {
    const geardyn::Model<double> model = geardyn::urdf::loadFile(coupled), diagonal = geardyn::urdf::loadFile(peer);
    const Eigen::MatrixXd gamma = geardyn::couplingMatrix(model);
    ASSERT_EQ(gamma, (Eigen::MatrixXd(2, 2) << 10, 5, 4, -8).finished());
    const Eigen::VectorXd q = Eigen::Vector2d(1, 0.3), dq = Eigen::Vector2d(0.5, -1), ddq = Eigen::Vector2d(2, -3);
    geardyn::Data<double> data(model), peer_data(diagonal);
    const Eigen::VectorXd usual = geardyn::rnea(model, data, q, dq, ddq, RotorModel::Approximate);
    const Eigen::VectorXd expected = usual - Eigen::Vector2d(0.0168 * ddq[1], 0.0168 * ddq[0]);
    const Eigen::VectorXd got = geardyn::rnea(diagonal, peer_data, q, dq, ddq, RotorModel::Approximate);
    EXPECT_TRUE(got.isApprox(expected, 1e-12)) << got.transpose() << " against " << expected.transpose();
  }
  const Outcome result = run({"info", coupled});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(words(lineStarting(result.out, "  #  joint  q ")),
            (Strings{"#", "joint", "q", "dq", "ddq", "max|tau_complete", "-", "tau_usual|", "max|tau_complete|", "ratio",
                     "max|tau_complete", "-", "tau_diagonal|", "ratio"}))
      << result.out;
  EXPECT_NE(result.out.find("what a peer's armature vector holds"), std::string::npos) << result.out;
  for (const auto& [number, joint] : {std::pair{"1", "j1"}, std::pair{"2", "j2"}}) {
    const Strings row = comparisonRow(result.out, number, joint);
    ASSERT_EQ(row.size(), 14u) << result.out;  // "#", joint, q (3 words), dq (2), ddq (2), five numbers
    const double usual = toDouble(row[9]), complete = toDouble(row[10]), diagonal = toDouble(row[12]);
    EXPECT_GT(usual, 0) << joint << ": the complete model's gyroscopic terms";
    EXPECT_GT(diagonal, usual) << joint << ": leaving out A_12 misses more";
    EXPECT_GT(complete, diagonal) << joint;
  }

  // One-entry rows (a gear on each joint), and a differential whose cross terms cancel
  // (rows (10, 10) and (10, −10) with equal inertias: A_12 = 4e-4·100 − 4e-4·100 = 0):
  // A is diagonal, the diagonal-only armature is the usual model, and info prints the
  // usual model's columns only.
  const std::string balanced = file("balanced.urdf", differential("j1:10 j2:10", "j1:10 j2:-10", "4e-4"));
  for (const std::string& path : {peer, balanced}) {
    const Outcome one = run({"info", path});
    ASSERT_EQ(one.status, 0) << one.err;
    EXPECT_EQ(one.out.find("tau_diagonal"), std::string::npos) << path << "\n" << one.out;
    std::string text = one.out;  // its paragraphs on one line
    std::replace(text.begin(), text.end(), '\n', ' ');
    EXPECT_NE(text.find(path == peer ? "Usual model (rotors as diagonal armature k_r^2 I_m) against the complete one"
                                     : "Usual model (rotors as armature: Gamma^T diag(I_m) Gamma added to B; diagonal "
                                       "here, the cross terms of the coupling rows cancelling, so it is also what a "
                                       "peer's armature vector holds)"),
              std::string::npos)
        << path << "\n" << one.out;
    EXPECT_NE(one.out.find("max|tau_complete - tau_usual|  max|tau_complete|  ratio\n"), std::string::npos) << path;
    EXPECT_EQ(comparisonRow(one.out, "2", "j2").size(), 12u) << path << "\n" << one.out;  // three numbers
  }
}

TEST_F(Cli, UrdfFloatingJointKeepsItsName) {
  // A `floating` joint from a bodiless root makes the free-flyer, with or without
  // --floating-base's option; its columns carry its own name.
  const std::string model = file("floating.urdf", R"(<?xml version="1.0"?>
<robot name="hopper">
  <link name="world"/>
  <joint name="float" type="floating"><parent link="world"/><child link="body"/></joint>
  <link name="body">
    <inertial><origin xyz="0 0 0.05"/><mass value="4"/><inertia ixx="0.04" iyy="0.05" izz="0.06" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="leg" type="prismatic">
    <parent link="body"/><child link="foot"/><axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.3" velocity="2" effort="100"/>
  </joint>
  <link name="foot">
    <inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>
)");
  const Outcome states = run({"template", model});
  ASSERT_EQ(states.status, 0) << states.err;
  EXPECT_EQ(states.out, "t,q:float.x,q:float.y,q:float.z,q:float.qx,q:float.qy,q:float.qz,q:float.qw,q:leg,"
                        "dq:float.vx,dq:float.vy,dq:float.vz,dq:float.wx,dq:float.wy,dq:float.wz,dq:leg,"
                        "ddq:float.vx,ddq:float.vy,ddq:float.vz,ddq:float.wx,ddq:float.wy,ddq:float.wz,ddq:leg\n"
                        "0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n");
  const std::string path = file("states.csv", "q:float.x,q:float.y,q:float.z,q:float.qx,q:float.qy,q:float.qz,"
                                              "q:float.qw,q:leg,dq:float.vx,dq:float.vy,dq:float.vz,dq:float.wx,"
                                              "dq:float.wy,dq:float.wz,dq:leg,ddq:float.vx,ddq:float.vy,ddq:float.vz,"
                                              "ddq:float.wx,ddq:float.wy,ddq:float.wz,ddq:leg\n"
                                              "0.1,-0.2,0.5,0.1,0.2,-0.3,0.9273618495495703,0.1,"
                                              "0.3,-0.1,0.2,1.5,-0.5,0.25,0.4,1,2,-3,0.5,-1,2,-4\n");
  const Outcome result = run({"torques", model, path});
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err, "");
  expectTorquesByName(geardyn::urdf::loadFile(model), path, result.out);
  const Outcome described = run({"info", model});
  ASSERT_EQ(described.status, 0) << described.err;
  EXPECT_EQ(lines(described.out).at(1), "floating base: free-flyer 'float' from 'world' to link 'body'");
  EXPECT_NE(described.out.find("in the world frame (link 'world')"), std::string::npos) << described.out;
}

TEST_F(Cli, FloatingBaseOptionInEveryHelp) {
  for (const Strings& args : {Strings{"--help"}, Strings{"info", "--help"}, Strings{"template", "--help"},
                              Strings{"torques", "--help"}}) {
    const Outcome result = run(args);
    EXPECT_NE(result.out.find("--floating-base"), std::string::npos) << args[0] << " " << args.back();
  }
}

// ---- streaming: memory independent of the number of rows ------------------------------

// Under AddressSanitizer (./run sanitize) the tool is several times slower: fewer rows
// there, still a hundred times as many as the small run. GEARDYN_CLI_STREAM_ROWS, if set,
// gives the number of rows of the large run.
#if defined(__SANITIZE_ADDRESS__)
#define GEARDYN_CLI_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GEARDYN_CLI_TEST_ASAN 1
#endif
#endif
#ifdef GEARDYN_CLI_TEST_ASAN
constexpr long kStreamRows = 200'000;
#else
constexpr long kStreamRows = 1'000'000;
#endif

long streamRows() {
  const char* rows = std::getenv("GEARDYN_CLI_STREAM_ROWS");
  return rows ? std::atol(rows) : kStreamRows;
}

/// What a run of the tool through pipes gave: its exit status, peak resident memory,
/// the output's line count and the first output line that was not the expected one.
struct Streamed {
  int status = -1;
  long max_rss_kb = 0;
  long lines = 0;
  std::string mismatch;
  double seconds = 0;
};

/// Writes all of `text` to `fd`; false if the reader has gone (EPIPE).
bool writeAll(int fd, const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t written = ::write(fd, text.data() + done, text.size() - done);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    done += static_cast<std::size_t>(written);
  }
  return true;
}

/// Runs `geardyn args...` (a fork and exec of its own, not a shell, so that the peak
/// memory wait4 reports is the tool's) with `header` and then `rows` rows written into
/// its standard input through a pipe as it reads them, row r being
/// "<r>," + bodies[r % bodies.size()]. Its standard output is read as it comes (nothing
/// kept but the current line): output line r + 1 must be "<r>," + expected[r % size].
/// Its standard error goes to `err_path`.
Streamed stream(const Strings& args, const std::string& header, const Strings& bodies, const Strings& expected,
                long rows, const std::string& err_path) {
  Streamed result;
  // A tool that stops reading early must fail the test, not kill it: EPIPE, not SIGPIPE.
  struct IgnoreSigpipe {
    IgnoreSigpipe() : previous(std::signal(SIGPIPE, SIG_IGN)) {}
    ~IgnoreSigpipe() { std::signal(SIGPIPE, previous); }
    void (*previous)(int);
  } ignore_sigpipe;
  int in[2], out[2];
  if (::pipe(in) != 0 || ::pipe(out) != 0) {
    ADD_FAILURE() << "pipe: " << std::strerror(errno);
    return result;
  }
  std::vector<std::string> argv_text{GEARDYN_CLI};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_text) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (err < 0 || ::dup2(in[0], 0) < 0 || ::dup2(out[1], 1) < 0 || ::dup2(err, 2) < 0) ::_exit(127);
    for (const int fd : {in[0], in[1], out[0], out[1], err}) ::close(fd);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  if (pid < 0) {
    ADD_FAILURE() << "fork: " << std::strerror(errno);
    ::close(in[1]);
    ::close(out[0]);
    return result;
  }

  std::thread reader([&] {
    std::string line, buffer(1 << 16, '\0');
    for (ssize_t got; (got = ::read(out[0], buffer.data(), buffer.size())) != 0;) {
      if (got < 0) {
        if (errno == EINTR) continue;
        break;
      }
      for (ssize_t k = 0; k < got; ++k) {
        if (buffer[k] != '\n') {
          line += buffer[k];
          continue;
        }
        if (result.lines > 0 && result.mismatch.empty()) {
          // No allocation per line: under ASan freed memory is quarantined, and this
          // process's pages count in the peak of the next child it forks.
          const long r = result.lines - 1;
          char number[32];
          const auto length = static_cast<std::size_t>(std::snprintf(number, sizeof number, "%ld,", r));
          const std::string& body = expected[static_cast<std::size_t>(r) % expected.size()];
          if (line.size() != length + body.size() || line.compare(0, length, number) != 0 ||
              line.compare(length, std::string::npos, body) != 0) {
            result.mismatch = "output line " + std::to_string(r + 2) + ": '" + line + "', expected '" + number + body + "'";
          }
        }
        ++result.lines;
        line.clear();
      }
    }
    ::close(out[0]);
  });

  std::string chunk = header;
  bool open = true;
  for (long r = 0; r < rows && open; ++r) {
    chunk += std::to_string(r);
    chunk += ',';
    chunk += bodies[static_cast<std::size_t>(r) % bodies.size()];
    chunk += '\n';
    if (chunk.size() > (1 << 16)) {
      open = writeAll(in[1], chunk);
      chunk.clear();
    }
  }
  if (open) writeAll(in[1], chunk);
  ::close(in[1]);
  reader.join();

  int status = 0;
  struct rusage usage {};
  if (::wait4(pid, &status, 0, &usage) != pid) ADD_FAILURE() << "wait4: " << std::strerror(errno);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.max_rss_kb = usage.ru_maxrss;  // kB on Linux
  return result;
}

TEST_F(Cli, TorquesStreamsMemoryIndependentOfTheRowCount) {
  // Rows cycle through 97 states within the elbow's limits, each written with 17 digits;
  // their torques are computed here by rnea on the same doubles, read back from the text.
  const std::string model_path = modelPath("elbow");
  const geardyn::Model<double> model = geardyn::urdf::loadFile(model_path);
  Strings bodies, expected;
  for (int k = 0; k < 97; ++k) {
    Eigen::VectorXd q(3), dq(3), ddq(3);
    q << 0.02 * k - 1, 0.03 * k - 0.5, -0.025 * k + 1.2;
    dq << 0.05 * k - 2.4, 2 - 0.04 * k, 0.01 * k;
    ddq << 0.1 * k - 5, -0.07 * k + 3, 0.2 * k - 9;
    Strings cells;
    for (Eigen::VectorXd* v : {&q, &dq, &ddq}) {
      for (int j = 0; j < 3; ++j) {
        char text[32];
        std::snprintf(text, sizeof text, "%.17g", (*v)[j]);
        cells.push_back(text);
        (*v)[j] = toDouble(text);
      }
    }
    bodies.push_back(joined(cells));
    expected.push_back(joined(rneaText(model, RotorModel::Complete, q, dq, ddq)));
  }
  const std::string header = joined(kElbowColumns) + "\n";
  const std::string err = (dir_ / "stderr").string();
  const Strings args{"torques", model_path, "-"};

  // A run that keeps nothing first, for the floor of what a child of this process can
  // measure (its peak includes this process's pages at the fork).
  const Streamed floor = stream({"--version"}, "", {""}, {""}, 0, err);
  const long small_rows = 10'000, large_rows = streamRows();
  const Streamed small = stream(args, header, bodies, expected, small_rows, err);
  EXPECT_EQ(small.status, 0) << readFile(err);
  EXPECT_EQ(small.lines, small_rows + 1);
  EXPECT_EQ(small.mismatch, "");
  const Streamed large = stream(args, header, bodies, expected, large_rows, err);
  EXPECT_EQ(large.status, 0) << readFile(err);
  EXPECT_EQ(readFile(err), "") << "every row within the limits";
  EXPECT_EQ(large.lines, large_rows + 1) << "the header and one line per row";
  EXPECT_EQ(large.mismatch, "");

  std::printf("[ memory   ] peak RSS of `geardyn torques` (wait4): %ld rows %ld kB (%.2f s), %ld rows %ld kB (%.2f s); "
              "`geardyn --version` %ld kB\n",
              small_rows, small.max_rss_kb, small.seconds, large_rows, large.max_rss_kb, large.seconds,
              floor.max_rss_kb);
  RecordProperty("small_rows_max_rss_kb", std::to_string(small.max_rss_kb));
  RecordProperty("large_rows_max_rss_kb", std::to_string(large.max_rss_kb));
  EXPECT_LE(large.max_rss_kb, std::max(small.max_rss_kb * 3 / 2, small.max_rss_kb + 4096))
      << large_rows << " rows took " << large.max_rss_kb << " kB, " << small_rows << " rows " << small.max_rss_kb
      << " kB: the memory grows with the number of rows";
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
      {{"torques", "--help"}, "Usage: geardyn torques"}, {{"torques", "--model", "rigid", "-h"}, "Usage: geardyn torques"},
      {{"template", "--help"}, "Usage: geardyn template"}, {{"template", "--joints", "a", "-h"}, "Usage: geardyn template"}};
  for (const auto& [args, usage] : cases) {
    const Outcome result = run(args);
    EXPECT_EQ(result.status, 0) << args[0];
    EXPECT_EQ(result.out.rfind(usage, 0), 0u) << result.out;
    EXPECT_EQ(result.err, "");
  }
  const auto help = [this](const Strings& args) { return run(args).out; };
  for (const char* option : {"--srdf FILE", "--strict", "template MODEL.urdf"}) {
    EXPECT_NE(help({"--help"}).find(option), std::string::npos) << option;
  }
  for (const char* option : {"--srdf FILE", "--strict"}) {
    EXPECT_NE(help({"info", "--help"}).find(option), std::string::npos) << option;
  }
  for (const char* option : {"--joints A,B,...", "--hold JOINT=VALUE", "--hold STATE", "--srdf FILE", "--strict",
                             "after the output of\nthe rows before it"}) {
    EXPECT_NE(help({"torques", "--help"}).find(option), std::string::npos) << option;
  }
  EXPECT_NE(help({"template", "--help"}).find("--joints A,B,..."), std::string::npos);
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
