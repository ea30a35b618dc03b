// Drake's published iiwa 14 and Panda URDFs (tests/models/drake, copied unchanged from
// RobotLocomotion/models): they load without a warning, every joint with the rotor Drake
// reads from its <drake:gear_ratio> and <drake:rotor_inertia> (the placeholder
// <mechanicalReduction>1</mechanicalReduction> beside them is not read, as in Drake), and
// the approximate model adds Drake's reflected inertia k_r² I_m. A copy whose
// <mechanicalReduction> differs from the Drake gear ratio keeps Drake's and warns once,
// naming both. Their torques against Pinocchio: tests/pinocchio (pinocchio_crosscheck.*).
#include <geardyn/geardyn.hpp>
#include <geardyn/urdf.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace drake_models_test {

using geardyn::RotorModel;

// The rotor of one joint as the file gives it: <drake:gear_ratio value=...> and
// <drake:rotor_inertia value=...> of the joint's <transmission><actuator>.
struct DrakeRotor {
  const char* joint;
  double gear_ratio;
  double rotor_inertia;
};

struct DrakeModel {
  const char* file;
  std::vector<DrakeRotor> rotors;
};

// Copied from the files (tests/models/drake/README.md): the iiwa's joint 5 has k_r = 100,
// its joints 6 and 7 the smaller rotor.
const std::vector<DrakeModel>& drakeModels() {
  static const std::vector<DrakeModel> models = {
      {"iiwa14_no_collision.urdf",
       {{"iiwa_joint_1", 160, 0.0001321},
        {"iiwa_joint_2", 160, 0.0001321},
        {"iiwa_joint_3", 160, 0.0001321},
        {"iiwa_joint_4", 160, 0.0001321},
        {"iiwa_joint_5", 100, 0.0001321},
        {"iiwa_joint_6", 160, 0.0000454},
        {"iiwa_joint_7", 160, 0.0000454}}},
      {"panda_arm.urdf",
       {{"panda_joint1", 100, 0.0000605721456},
        {"panda_joint2", 100, 0.0000605721456},
        {"panda_joint3", 100, 0.0000462474144},
        {"panda_joint4", 100, 0.0000462474144},
        {"panda_joint5", 100, 0.0000205544064},
        {"panda_joint6", 100, 0.0000205544064},
        {"panda_joint7", 100, 0.0000205544064}}},
  };
  return models;
}

std::string fixture(const std::string& file) { return std::string(GEARDYN_DRAKE_MODELS_DIR) + "/" + file; }

std::string readText(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string warningsText(const geardyn::urdf::LoadReport& report) {
  std::string text;
  for (const auto& warning : report.warnings) text += "\n  " + warning.text();
  return text;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// `number` appears in `text` as a number of its own (not as part of another one).
bool mentionsNumber(const std::string& text, const std::string& number) {
  return std::regex_search(text, std::regex("(^|[^0-9.])" + number + "(\\.0*)?([^0-9.]|$)"));
}

TEST(DrakeModels, LoadWithoutWarningAndWithDrakesRotors) {
  for (const DrakeModel& drake : drakeModels()) {
    SCOPED_TRACE(drake.file);
    const std::string path = fixture(drake.file);
    // What the test claims about the files: one placeholder <mechanicalReduction>1 per
    // joint, beside Drake's own tags.
    const std::string text = readText(path);
    EXPECT_EQ(count(text, "<mechanicalReduction>1</mechanicalReduction>"), 7);
    EXPECT_EQ(count(text, "<drake:gear_ratio "), 7);
    EXPECT_EQ(count(text, "<drake:rotor_inertia "), 7);

    geardyn::urdf::LoadReport report;
    const geardyn::Model<double> model = geardyn::urdf::loadFile(path, {}, &report);
    EXPECT_TRUE(report.warnings.empty()) << report.warnings.size() << " warnings:" << warningsText(report);
    ASSERT_EQ(model.nv(), 7);
    for (const DrakeRotor& expected : drake.rotors) {
      SCOPED_TRACE(expected.joint);
      const int i = model.jointIndex(expected.joint);
      const auto& rotor = model.rotor(i);
      ASSERT_TRUE(rotor.has_value());
      EXPECT_DOUBLE_EQ(rotor->gear_ratio, expected.gear_ratio);
      EXPECT_DOUBLE_EQ(rotor->axial_inertia, expected.rotor_inertia);
      // Drake's rotor is its reflected inertia only: no rigid body of its own.
      EXPECT_EQ(rotor->mass, 0.0);
      EXPECT_EQ(rotor->transverse_inertia, 0.0);
    }

    // Nothing to warn about, so strict loading loads them too.
    geardyn::urdf::LoadOptions strict;
    strict.strict = true;
    EXPECT_NO_THROW(geardyn::urdf::loadFile(path, strict));
  }
}

// approximate − rigid = diag(k_r² I_m) q̈ (Drake's reflected inertia) on a random state.
TEST(DrakeModels, ApproximateModelAddsReflectedInertia) {
  std::mt19937 random(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const DrakeModel& drake : drakeModels()) {
    SCOPED_TRACE(drake.file);
    geardyn::urdf::LoadReport report;
    const geardyn::Model<double> model = geardyn::urdf::loadFile(fixture(drake.file), {}, &report);
    ASSERT_EQ(model.nv(), 7);
    Eigen::VectorXd q(7), dq(7), ddq(7), reflected(7);
    for (int k = 0; k < 7; ++k) {
      q[k] = 2.0 * unit(random);
      dq[k] = 2.0 * unit(random);
      ddq[k] = 5.0 * unit(random);
    }
    for (const DrakeRotor& expected : drake.rotors) {
      reflected[model.jointIndex(expected.joint) - 1] =
          expected.gear_ratio * expected.gear_ratio * expected.rotor_inertia;
    }
    geardyn::Data<double> data(model);
    const Eigen::VectorXd rigid = geardyn::rnea(model, data, q, dq, ddq, RotorModel::Rigid);
    const Eigen::VectorXd approximate = geardyn::rnea(model, data, q, dq, ddq, RotorModel::Approximate);
    const Eigen::VectorXd expected = reflected.cwiseProduct(ddq);
    EXPECT_LT((approximate - rigid - expected).lpNorm<Eigen::Infinity>(), 1e-12 * std::max(1.0, rigid.norm()))
        << "approximate - rigid: " << (approximate - rigid).transpose() << "\nk_r^2 I_m ddq: " << expected.transpose();
  }
}

// A <mechanicalReduction> that is not the placeholder 1 and differs from the
// <drake:gear_ratio> beside it: Drake's gear ratio wins, with one warning naming both.
TEST(DrakeModels, MechanicalReductionBesideDrakeGearRatioWarns) {
  std::string text = readText(fixture("iiwa14_no_collision.urdf"));
  // The first transmission's actuator is iiwa_joint_1's, with drake:gear_ratio 160.
  const std::string placeholder = "<mechanicalReduction>1</mechanicalReduction>";
  const size_t at = text.find(placeholder);
  ASSERT_NE(at, std::string::npos);
  ASSERT_LT(text.find("<joint name=\"iiwa_joint_1\">", text.find("<transmission")), at);
  const std::string after = text.substr(at + placeholder.size(), 80);
  ASSERT_EQ(after.find("<drake:gear_ratio value=\"160.0\""), after.find_first_not_of(" \t\r\n")) << after;
  text.replace(at, placeholder.size(), "<mechanicalReduction>50</mechanicalReduction>");
  const std::string path = testing::TempDir() + "drake_models_test_iiwa14_reduction_50.urdf";
  {
    std::ofstream out(path);
    out << text;
  }

  geardyn::urdf::LoadReport report;
  const geardyn::Model<double> model = geardyn::urdf::loadFile(path, {}, &report);
  const auto& rotor = model.rotor(model.jointIndex("iiwa_joint_1"));
  ASSERT_TRUE(rotor.has_value());
  EXPECT_DOUBLE_EQ(rotor->gear_ratio, 160.0);
  EXPECT_DOUBLE_EQ(rotor->axial_inertia, 0.0001321);
  ASSERT_EQ(report.warnings.size(), 1u) << warningsText(report);
  const std::string& message = report.warnings[0].message;
  EXPECT_TRUE(mentionsNumber(message, "50")) << message;
  EXPECT_TRUE(mentionsNumber(message, "160")) << message;
  EXPECT_EQ(report.warnings[0].source, path);
  EXPECT_GT(report.warnings[0].line, 0);
  // The other joints keep their rotors.
  EXPECT_DOUBLE_EQ(model.rotor(model.jointIndex("iiwa_joint_5"))->gear_ratio, 100.0);
}

}  // namespace drake_models_test
