#include "commands.hpp"

#include "csv.hpp"

#include <geardyn/geardyn.hpp>
#include <geardyn/urdf.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace geardyn::cli {
namespace {

// ---- Text output of `info` ------------------------------------------------------

/// A number for people to read: 6 significant digits.
std::string text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

/// A fraction as a percentage, 3 significant digits.
std::string percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g%%", 100 * fraction);
  return buffer;
}

/// A number, or "-" when it is infinite (an absent limit).
std::string textOrNone(double value) { return std::isfinite(value) ? text(value) : "-"; }

std::string text(const Eigen::Vector3d& v) { return "[" + text(v.x()) + ", " + text(v.y()) + ", " + text(v.z()) + "]"; }

/// Rows of cells printed as left-aligned columns, two spaces apart, under a heading row.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> heading) { rows_.push_back(std::move(heading)); }
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void print(std::ostream& out) const {
    std::vector<std::size_t> widths;
    for (const auto& row : rows_) {
      widths.resize(std::max(widths.size(), row.size()));
      for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
    }
    for (const auto& row : rows_) {
      std::string line;
      for (std::size_t c = 0; c < row.size(); ++c) {
        line += row[c];
        if (c + 1 < row.size()) line += std::string(widths[c] - row[c].size() + 2, ' ');
      }
      out << "  " << line << "\n";
    }
  }

 private:
  std::vector<std::vector<std::string>> rows_;
};

const char* typeName(JointType type) { return type == JointType::Revolute ? "revolute" : "prismatic"; }

/// The unit of a coordinate of a joint of this type, with `suffix` appended ("/s", "/s^2").
std::string unit(JointType type, const char* suffix) {
  return std::string(type == JointType::Revolute ? "rad" : "m") + suffix;
}

// ---- Sampling for the model comparison of `info` --------------------------------

/// Uniform doubles from a fixed seed, the same on every platform: std::mt19937_64 is
/// specified exactly, std::uniform_real_distribution is not.
class Uniform {
 public:
  explicit Uniform(unsigned seed) : engine_(seed) {}
  /// A value in [low, high).
  double operator()(double low, double high) {
    const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return low + (high - low) * unit;
  }

 private:
  std::mt19937_64 engine_;
};

/// Where the states of joint i are drawn: q in [q_low, q_high], dq in ±dq_max,
/// ddq in ±ddq_max.
struct SampleRange {
  double q_low, q_high, dq_max, ddq_max;
};

inline constexpr double kUnlimitedPosition = 3.141592653589793;  // ± this without position limits
inline constexpr double kDefaultSpeed = 2.0;                   // ± this without a velocity limit
inline constexpr double kAcceleration = 10.0;                  // ± this always

/// The position range of joint i, if it has one: a lower limit below the upper one (either
/// may be infinite).
std::optional<std::pair<double, double>> positionRange(const Model<double>& model, int i) {
  const auto& limits = model.limits(i);
  if (!limits || !(limits->lower < limits->upper)) return std::nullopt;
  return std::make_pair(limits->lower, limits->upper);
}

/// The velocity limit of joint i, if it has one (finite, positive).
std::optional<double> velocityLimit(const Model<double>& model, int i) {
  const auto& limits = model.limits(i);
  if (!limits || !std::isfinite(limits->velocity) || !(limits->velocity > 0)) return std::nullopt;
  return limits->velocity;
}

SampleRange sampleRange(const Model<double>& model, int i) {
  SampleRange range{-kUnlimitedPosition, kUnlimitedPosition, kDefaultSpeed, kAcceleration};
  if (const auto position = positionRange(model, i)) {
    if (std::isfinite(position->first)) range.q_low = position->first;
    if (std::isfinite(position->second)) range.q_high = position->second;
  }
  if (const auto velocity = velocityLimit(model, i)) range.dq_max = *velocity;
  return range;
}

/// Per joint, over the samples: the largest |τ_complete − τ_approximate| and |τ_complete|.
struct Comparison {
  Eigen::VectorXd max_difference, max_complete;
};

Comparison compareRotorModels(const Model<double>& model, const std::vector<SampleRange>& ranges) {
  const int n = model.nv();
  Data<double> data(model);
  Uniform uniform(info_seed);
  Comparison result{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  Eigen::VectorXd q(n), dq(n), ddq(n);
  for (int sample = 0; sample < info_samples; ++sample) {
    for (int j = 0; j < n; ++j) q[j] = uniform(ranges[j].q_low, ranges[j].q_high);
    for (int j = 0; j < n; ++j) dq[j] = uniform(-ranges[j].dq_max, ranges[j].dq_max);
    for (int j = 0; j < n; ++j) ddq[j] = uniform(-ranges[j].ddq_max, ranges[j].ddq_max);
    const Eigen::VectorXd complete = rnea(model, data, q, dq, ddq, RotorModel::Complete);
    const Eigen::VectorXd& approximate = rnea(model, data, q, dq, ddq, RotorModel::Approximate);
    result.max_difference = result.max_difference.cwiseMax((complete - approximate).cwiseAbs());
    result.max_complete = result.max_complete.cwiseMax(complete.cwiseAbs());
  }
  return result;
}

// ---- Loading, warnings ------------------------------------------------------------

/// The name of the states document in messages: "<stdin>" for "-".
std::string statesName(const std::string& path) { return path == "-" ? "<stdin>" : path; }

/// Writes one warning line.
void warn(std::ostream& warnings, const std::string& text) { warnings << "geardyn: warning: " << text << "\n"; }

/// The model of `request`, its loader's warnings written to `warnings`.
Model<double> load(const ModelRequest& request, urdf::LoadReport& report, std::ostream& warnings) {
  Model<double> model = urdf::loadFile(request.path, request.options, &report);
  for (const urdf::Diagnostic& warning : report.warnings) warn(warnings, warning.text());
  return model;
}

/// "'a', 'b', 'c'".
std::string quotedList(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "'" : ", '") + name + "'";
  return text;
}

/// The moving joints of `model` by name: their numbers 1..n.
std::map<std::string, int> jointNumbers(const Model<double>& model) {
  std::map<std::string, int> numbers;
  for (int i = 1; i <= model.jointCount(); ++i) numbers.emplace(model.jointName(i), i);
  return numbers;
}

/// The names of the moving joints of `model`, in model order.
std::vector<std::string> jointNames(const Model<double>& model) {
  std::vector<std::string> names;
  for (int i = 1; i <= model.jointCount(); ++i) names.push_back(model.jointName(i));
  return names;
}

/// A UsageError for `names`, given to `option`, that are not moving joints of the model.
UsageError notJoints(const std::string& command, const std::string& option, const std::vector<std::string>& names,
                     const Model<double>& model, const std::string& path) {
  return UsageError(command, option + ": " + quotedList(names) + (names.size() == 1 ? " is not a moving joint" :
                                                                                     " are not moving joints") +
                                 " of " + path + " (its moving joints: " + quotedList(jointNames(model)) + ")");
}

/// The numbers, in model order, of the joints `joints` names (all if none).
/// @throws UsageError for names that are not moving joints of the model, or given twice.
std::vector<int> selectJoints(const std::string& command, const Model<double>& model, const std::string& path,
                              const std::optional<std::vector<std::string>>& joints) {
  std::vector<int> selected;
  if (!joints) {
    for (int i = 1; i <= model.jointCount(); ++i) selected.push_back(i);
    return selected;
  }
  const std::map<std::string, int> numbers = jointNumbers(model);
  std::vector<std::string> unknown;
  for (const std::string& name : *joints) {
    const auto found = numbers.find(name);
    if (found == numbers.end()) {
      unknown.push_back(name);
    } else if (std::find(selected.begin(), selected.end(), found->second) != selected.end()) {
      throw UsageError(command, "--joints: '" + name + "' is given twice");
    } else {
      selected.push_back(found->second);
    }
  }
  if (!unknown.empty()) throw notJoints(command, "--joints", unknown, model, path);
  std::sort(selected.begin(), selected.end());
  return selected;
}

// ---- Joint limits ---------------------------------------------------------------------

/// "[lower, upper] rad".
std::string rangeText(double lower, double upper, JointType type) {
  return "[" + text(lower) + ", " + text(upper) + "] " + unit(type, "");
}

/// Counts the rows whose q or dq are outside the joint limits, and keeps the first
/// finding, for one warning at the end. Allocates nothing per row.
class LimitCheck {
 public:
  /// Checks the joints `joints` (numbers 1..n) of `model`.
  LimitCheck(const Model<double>& model, const std::vector<int>& joints) : model_(model) {
    for (const int i : joints) {
      const auto range = positionRange(model, i);
      const auto velocity = velocityLimit(model, i);
      if (range || velocity) {
        bounds_.push_back({i, range ? range->first : -kInfinity, range ? range->second : kInfinity,
                           velocity.value_or(kInfinity)});
      }
    }
  }

  /// The row of `line` with positions q and velocities dq (all joints, 0-based).
  void check(int line, const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
    for (const Bound& bound : bounds_) {
      const double position = q[bound.joint - 1], velocity = dq[bound.joint - 1];
      const bool q_outside = position < bound.lower || position > bound.upper;
      if (q_outside || std::abs(velocity) > bound.velocity) {
        if (rows_outside_++ == 0) first_ = {line, bound.joint, q_outside, q_outside ? position : velocity};
        return;
      }
    }
  }

  /// The warning about `rows` rows of `source`, if some were outside the limits.
  std::optional<std::string> warning(const std::string& source, long rows) const {
    if (rows_outside_ == 0) return std::nullopt;
    const int i = first_.joint;
    const JointType type = model_.jointType(i);
    const auto& limits = *model_.limits(i);
    const std::string what =
        first_.position ? "q = " + text(first_.value) + " outside " + rangeText(limits.lower, limits.upper, type)
                        : "dq = " + text(first_.value) + " beyond +-" + text(limits.velocity) + " " + unit(type, "/s");
    return source + ": " + std::to_string(rows_outside_) + " of " + std::to_string(rows) + " row" +
           (rows == 1 ? " is" : "s are") + " outside the joint limits (the torques are computed all the same); " +
           "the first: line " + std::to_string(first_.line) + ", joint '" + model_.jointName(i) + "', " + what;
  }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  struct Bound {
    int joint;
    double lower, upper, velocity;
  };
  struct Finding {
    int line = 0, joint = 0;
    bool position = false;  // q outside [lower, upper], else |dq| beyond the velocity limit
    double value = 0;
  };
  const Model<double>& model_;
  std::vector<Bound> bounds_;
  long rows_outside_ = 0;
  Finding first_;
};

// ---- The held joints of --joints and --hold ---------------------------------------

/// The group state `name` of the SRDF of `request`.
/// @throws UsageError without --srdf, or if the SRDF has no such state.
const urdf::GroupState& groupState(const ModelRequest& request, const urdf::LoadReport& report,
                                   const std::string& name) {
  if (request.options.srdf.empty()) {
    throw UsageError("torques", "--hold " + name + ": a group state (a name without '=') needs --srdf FILE");
  }
  std::vector<std::string> names;
  for (const urdf::GroupState& state : report.group_states) {
    if (state.name == name) return state;
    names.push_back(state.name);
  }
  throw UsageError("torques", "--hold: " + request.options.srdf + " has no group state '" + name + "' (" +
                                  (names.empty() ? std::string("it has none") : "its group states: " + quotedList(names)) +
                                  ")");
}

/// Warns about the joints not read (not in `read`) whose position `q` is outside their
/// limits: `held[i]` if a --hold set joint i, else it is at 0 by default.
void warnHeldOutsideLimits(const Model<double>& model, const std::vector<int>& read, const Eigen::VectorXd& q,
                           const std::vector<bool>& held, std::ostream& warnings) {
  for (int i = 1; i <= model.jointCount(); ++i) {
    const auto range = positionRange(model, i);
    if (!range || std::find(read.begin(), read.end(), i) != read.end()) continue;
    if (q[i - 1] >= range->first && q[i - 1] <= range->second) continue;
    const std::string limits = rangeText(range->first, range->second, model.jointType(i));
    const std::string& name = model.jointName(i);
    warn(warnings, held[i] ? "--hold: joint '" + name + "' is held at " + text(q[i - 1]) + ", outside its limits " +
                                 limits
                           : "--joints: joint '" + name + "', not in --joints, is held at 0, outside its limits " +
                                 limits + " (--hold " + name + "=VALUE holds it elsewhere)");
  }
}

/// The positions every row starts from: the --hold values of the joints that are not
/// read (`read`: their numbers), 0 where no --hold gives one. Warns about a group state's
/// ignored joints and about held positions outside the joint limits.
Eigen::VectorXd heldPositions(const TorquesRequest& request, const Model<double>& model,
                              const urdf::LoadReport& report, const std::vector<int>& read, std::ostream& warnings) {
  const int n = model.nv();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  if (!request.holds.empty() && !request.joints) {
    throw UsageError("torques",
                     "--hold needs --joints: without it every joint is read from " + statesName(request.states_path));
  }
  const std::map<std::string, int> numbers = jointNumbers(model);
  const auto isRead = [&read](int i) { return std::find(read.begin(), read.end(), i) != read.end(); };
  std::vector<bool> held(n + 1, false);
  std::vector<std::string> unknown;
  for (const Hold& hold : request.holds) {
    if (!hold.value) {
      const urdf::GroupState& state = groupState(request.model, report, hold.name);
      if (!state.ignored.empty()) {
        warn(warnings, request.model.options.srdf + ": group state '" + state.name + "' names joints that are not " +
                           "moving joints of " + request.model.path + ", ignored: " + quotedList(state.ignored));
      }
      for (const auto& [joint, value] : state.values) {
        const int i = numbers.at(joint);
        if (isRead(i)) continue;  // its column in STATES.csv gives it
        q[i - 1] = value;
        held[i] = true;
      }
      continue;
    }
    const auto found = numbers.find(hold.name);
    if (found == numbers.end()) {
      unknown.push_back(hold.name);
    } else if (isRead(found->second)) {
      throw UsageError("torques", "--hold: joint '" + hold.name + "' is also in --joints (its values come from " +
                                      statesName(request.states_path) + ")");
    } else {
      q[found->second - 1] = *hold.value;
      held[found->second] = true;
    }
  }
  if (!unknown.empty()) throw notJoints("torques", "--hold", unknown, model, request.model.path);
  warnHeldOutsideLimits(model, read, q, held, warnings);
  return q;
}

// ---- Reading and writing CSV for `torques` and `template` ----------------------------

/// The stream of the states: standard input for "-", else `file` opened on `path`.
std::istream& openStates(const std::string& path, std::istream& standard_input, std::ifstream& file) {
  if (path == "-") return standard_input;
  file.open(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot open: " + std::strerror(errno));
  return file;
}

/// `fields` as one CSV line, each quoted as needed.
std::string csvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    csv::appendQuoted(line, fields[i]);
  }
  return line + "\n";
}

/// Appends a number for other programs: 17 significant digits, which read back to the
/// same double.
void appendExact(std::string& line, double value) {
  char buffer[32];
  const int length = std::snprintf(buffer, sizeof buffer, "%.17g", value);
  line.append(buffer, static_cast<std::size_t>(length));
}

const std::array<const char*, 3> kPrefixes{"q:", "dq:", "ddq:"};

/// Writes `line` to `out`, or throws Error if the output fails.
void write(std::ostream& out, const std::string& line) {
  out.write(line.data(), static_cast<std::streamsize>(line.size()));
  if (!out) throw Error("cannot write the output");
}

// ---- The sections of `info` that come from the loader's report ------------------------

/// The joints' <dynamics>, if any has one, and that they are not part of tau.
void printDynamics(const Model<double>& model, const urdf::LoadReport& report, std::ostream& out) {
  if (report.dynamics.empty()) return;
  const std::map<std::string, int> numbers = jointNumbers(model);
  out << "\nJoint friction (<dynamics> of the URDF): viscous damping in N m s/rad (revolute) or N s/m\n"
         "(prismatic), Coulomb friction in N m or N. They are not part of tau: geardyn computes the\n"
         "rigid-body and rotor torques; add them yourself if you need them (e.g. damping * dq +\n"
         "friction * sign(dq)).\n";
  TextTable table({"#", "joint", "damping", "friction"});
  for (const urdf::JointDynamics& dynamics : report.dynamics) {
    table.add({std::to_string(numbers.at(dynamics.joint)), dynamics.joint, text(dynamics.damping),
               text(dynamics.friction)});
  }
  table.print(out);
}

/// The SRDF's group states: how many joints each sets, which it ignores.
void printGroupStates(const std::string& srdf, const urdf::LoadReport& report, std::ostream& out) {
  out << "\nGroup states of " << srdf;
  if (report.group_states.empty()) {
    out << ": none.\n";
    return;
  }
  out << ":\nhow many moving joints each sets, and the joints it names that are not moving joints of\n"
         "the model (ignored). `geardyn torques --joints ... --hold NAME` holds the joints not in\n"
         "--joints at the values of one.\n";
  TextTable table({"name", "group", "sets", "ignores"});
  for (const urdf::GroupState& state : report.group_states) {
    std::string ignored;
    for (const std::string& joint : state.ignored) ignored += (ignored.empty() ? "" : ", ") + joint;
    table.add({state.name, state.group.empty() ? "-" : state.group, std::to_string(state.values.size()) + (state.values.size() == 1 ? " joint" : " joints"),
               ignored.empty() ? "-" : ignored});
  }
  table.print(out);
}

}  // namespace

void info(const ModelRequest& request, std::ostream& out, std::ostream& warnings) {
  urdf::LoadReport report;
  const Model<double> model = load(request, report, warnings);
  const std::string& model_path = request.path;
  const int n = model.nv();

  out << "Model " << model_path << ": " << n << " moving joints, base link '" << model.linkName(0)
      << "', gravity " << text(model.gravity()) << " m/s^2 in the base frame\n\n";

  out << "Joints, in model order (the order of the columns of `geardyn torques`). Limits in rad,\n"
         "rad/s, N m (revolute) or m, m/s, N (prismatic); '-': none.\n";
  TextTable joints({"#", "joint", "type", "parent", "lower", "upper", "velocity", "effort"});
  for (int i = 1; i <= n; ++i) {
    const JointLimits<double> limits = model.limits(i).value_or(JointLimits<double>());
    joints.add({std::to_string(i), model.jointName(i), typeName(model.jointType(i)), model.linkName(model.parent(i)),
                textOrNone(limits.lower), textOrNone(limits.upper), textOrNone(limits.velocity),
                textOrNone(limits.effort)});
  }
  joints.print(out);
  printDynamics(model, report, out);
  if (!request.options.srdf.empty()) printGroupStates(request.options.srdf, report, out);

  out << "\nRotors: gear ratio k_r (motor turns per joint unit), axial and transverse inertia\n"
         "I_m, I_t in kg m^2, mass in kg; centre (m) and spin axis in the frame of the mount link.\n"
         "Rotor body 'added': its mass and I_t are added to the mount's augmented link; 'in link':\n"
         "already in the mount link's inertial.\n";
  TextTable rotors({"#", "joint", "gear ratio", "I_m", "I_t", "mass", "mount", "centre", "axis", "rotor body"});
  for (int i = 1; i <= n; ++i) {
    if (const auto& rotor = model.rotor(i)) {
      rotors.add({std::to_string(i), model.jointName(i), text(rotor->gear_ratio), text(rotor->axial_inertia),
                  text(rotor->transverse_inertia), text(rotor->mass), model.linkName(rotor->mount),
                  text(*rotor->center), text(*rotor->axis), rotor->rigid_body_in_mount_inertial ? "in link" : "added"});
    } else {
      rotors.add({std::to_string(i), model.jointName(i), "no rotor"});
    }
  }
  rotors.print(out);

  out << "\nAugmented links (link i with the rotor bodies it carries), in the frame of link i,\n"
         "whose origin is on joint i: mass in kg, centre of mass in m, inertia about the centre\n"
         "of mass in kg m^2.\n";
  TextTable links({"#", "link", "mass", "centre of mass", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"});
  for (int i = 1; i <= n; ++i) {
    const AugmentedLink<double>& link = model.augmentedLink(i);
    const Eigen::Matrix3d& I = link.inertia_com;
    links.add({std::to_string(i), model.linkName(i), text(link.mass), text(link.com), text(I(0, 0)), text(I(1, 1)),
               text(I(2, 2)), text(I(0, 1)), text(I(0, 2)), text(I(1, 2))});
  }
  links.print(out);

  std::vector<SampleRange> ranges;
  for (int i = 1; i <= n; ++i) ranges.push_back(sampleRange(model, i));
  const Comparison comparison = compareRotorModels(model, ranges);
  out << "\nUsual model (rotors as diagonal armature k_r^2 I_m) against the complete one, over "
      << info_samples << "\nrandom states (seed " << info_seed
      << "), each coordinate uniform in its range: q within the joint limits\n(+-pi where there are none), "
         "dq within +-velocity limit (+-"
      << text(kDefaultSpeed) << " where there is none), ddq\nwithin +-" << text(kAcceleration)
      << ". tau in N m (revolute) or N (prismatic); ratio: the first maximum over the second.\n";
  TextTable compared({"#", "joint", "q", "dq", "ddq", "max|tau_complete - tau_usual|", "max|tau_complete|", "ratio"});
  for (int i = 1; i <= n; ++i) {
    const SampleRange& range = ranges[i - 1];
    const JointType type = model.jointType(i);
    const double difference = comparison.max_difference[i - 1], complete = comparison.max_complete[i - 1];
    compared.add({std::to_string(i), model.jointName(i),
                  "[" + text(range.q_low) + ", " + text(range.q_high) + "] " + unit(type, ""),
                  "+-" + text(range.dq_max) + " " + unit(type, "/s"),
                  "+-" + text(range.ddq_max) + " " + unit(type, "/s^2"), text(difference), text(complete),
                  complete > 0 ? percent(difference / complete) : "-"});
  }
  compared.print(out);
}

void stateTemplate(const TemplateRequest& request, std::ostream& out, std::ostream& warnings) {
  urdf::LoadReport report;
  const Model<double> model = load(request.model, report, warnings);
  const std::vector<int> joints = selectJoints("template", model, request.model.path, request.joints);
  std::vector<std::string> header{"t"}, row{"0"};
  for (const char* prefix : kPrefixes) {
    for (const int i : joints) {
      header.push_back(prefix + model.jointName(i));
      std::string value;
      const auto range = positionRange(model, i);
      appendExact(value, prefix == kPrefixes[0] && range ? std::clamp(0.0, range->first, range->second) : 0.0);
      row.push_back(value);
    }
  }
  write(out, csvLine(header) + csvLine(row));
  out.flush();
  if (!out) throw Error("cannot write the output");
}

void torques(const TorquesRequest& request, std::istream& standard_input, std::ostream& out, std::ostream& warnings) {
  urdf::LoadReport report;
  const Model<double> loaded = load(request.model, report, warnings);
  const Model<double> model = request.gravity ? loaded.withGravity(*request.gravity) : loaded;
  const int n = model.nv();
  const std::vector<int> read = selectJoints("torques", model, request.model.path, request.joints);
  std::array<Eigen::VectorXd, 3> state{heldPositions(request, model, report, read, warnings), Eigen::VectorXd::Zero(n),
                                       Eigen::VectorXd::Zero(n)};

  std::ifstream file;
  csv::Reader reader(openStates(request.states_path, standard_input, file), statesName(request.states_path));
  // The columns of q, dq, ddq of the joints read, each in model order.
  std::array<std::vector<std::size_t>, 3> columns;
  for (std::size_t k = 0; k < 3; ++k) {
    for (const int i : read) columns[k].push_back(reader.column(kPrefixes[k] + model.jointName(i)));
  }
  const std::optional<std::size_t> time = reader.find("t");

  std::vector<std::string> fields;
  if (time) fields.push_back("t");
  for (int i = 1; i <= n; ++i) fields.push_back("tau:" + model.jointName(i));
  write(out, csvLine(fields));

  Data<double> data(model);
  LimitCheck limits(model, read);
  csv::Row row;
  std::string line;
  long rows = 0;
  while (reader.next(row)) {
    for (std::size_t k = 0; k < 3; ++k) {
      for (std::size_t j = 0; j < read.size(); ++j) state[k][read[j] - 1] = reader.number(row, columns[k][j]);
    }
    limits.check(row.line, state[0], state[1]);
    const Eigen::VectorXd& tau = rnea(model, data, state[0], state[1], state[2], request.rotor_model);
    if (!tau.allFinite()) {
      throw Error(reader.source() + ":" + std::to_string(row.line) + ": the torques are not finite numbers");
    }
    line.clear();
    if (time) {
      csv::appendQuoted(line, row.fields[*time]);
      line += ',';
    }
    for (int j = 0; j < n; ++j) {
      if (j > 0) line += ',';
      appendExact(line, tau[j]);
    }
    line += '\n';
    write(out, line);
    ++rows;
  }
  out.flush();
  if (!out) throw Error("cannot write the output");
  if (const auto warning = limits.warning(reader.source(), rows)) warn(warnings, *warning);
}

}  // namespace geardyn::cli
