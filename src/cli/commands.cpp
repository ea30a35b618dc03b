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

const char* typeName(JointType type) {
  switch (type) {
    case JointType::Revolute:
      return "revolute";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::FreeFlyer:
      return "free-flyer";
  }
  return "?";
}

/// The unit of a position ("rad" or "m"), with `suffix` appended ("/s", "/s^2").
std::string unit(bool angular, const char* suffix) { return std::string(angular ? "rad" : "m") + suffix; }

/// The unit of the coordinate of a revolute or prismatic joint, with `suffix` appended.
std::string unit(JointType type, const char* suffix) { return unit(type == JointType::Revolute, suffix); }

// ---- The CSV columns of a joint ----------------------------------------------------

/// What a CSV column holds: a joint's positions (q:), velocities (dq:) or accelerations
/// (ddq:) in the states, its torques (tau:) in the output of `torques`.
enum class Quantity { Position, Velocity, Acceleration, Torque };

/// The quantities of a row of the states, in the order of the columns `template` writes.
constexpr std::array<Quantity, 3> kStateQuantities{Quantity::Position, Quantity::Velocity, Quantity::Acceleration};

const char* prefix(Quantity quantity) {
  switch (quantity) {
    case Quantity::Position:
      return "q:";
    case Quantity::Velocity:
      return "dq:";
    case Quantity::Acceleration:
      return "ddq:";
    case Quantity::Torque:
      return "tau:";
  }
  return "";
}

/// What follows a joint's name in its columns of `quantity`, one suffix per coordinate, in
/// their order in q (positions: nq of them) or in q̇, q̈ and τ (nv): "" for a revolute or
/// prismatic joint; for a free-flyer (Pinocchio's conventions) ".x" ".y" ".z" ".qx" ".qy"
/// ".qz" ".qw" for q, ".vx" ".vy" ".vz" ".wx" ".wy" ".wz" for dq and ddq, ".fx" ".fy" ".fz"
/// ".nx" ".ny" ".nz" for tau. The one place that names a joint's coordinates: template,
/// torques and info all use it (docs/cli.md, "Columns").
const std::vector<std::string>& columnSuffixes(JointType type, Quantity quantity) {
  static const std::vector<std::string> one{""};
  static const std::vector<std::string> pose{".x", ".y", ".z", ".qx", ".qy", ".qz", ".qw"};
  static const std::vector<std::string> twist{".vx", ".vy", ".vz", ".wx", ".wy", ".wz"};
  static const std::vector<std::string> wrench{".fx", ".fy", ".fz", ".nx", ".ny", ".nz"};
  if (type != JointType::FreeFlyer) return one;
  if (quantity == Quantity::Position) return pose;
  return quantity == Quantity::Torque ? wrench : twist;
}

/// One column of a joint: its name and the index of its coordinate in q (positions) or in
/// q̇, q̈, τ.
struct JointColumn {
  std::string name;
  int index;
};

/// Joint i's columns of `quantity`: prefix, joint name and suffix ("q:elbow",
/// "dq:root_joint.vx"), each with its coordinate's index (coordinates(i)).
std::vector<JointColumn> jointColumns(const Model<double>& model, int i, Quantity quantity) {
  if (model.mimic(i)) return {};  // it follows its source, and has no coordinate of its own
  const JointCoordinates& c = model.coordinates(i);
  const bool position = quantity == Quantity::Position;
  const std::vector<std::string>& suffixes = columnSuffixes(model.jointType(i), quantity);
  if (static_cast<int>(suffixes.size()) != (position ? c.nq : c.nv)) {
    throw Error("joint '" + model.jointName(i) + "' (" + typeName(model.jointType(i)) + ") has " +
                std::to_string(position ? c.nq : c.nv) + " coordinates, the tool names " +
                std::to_string(suffixes.size()));
  }
  std::vector<JointColumn> columns;
  for (std::size_t k = 0; k < suffixes.size(); ++k) {
    const int index = (position ? c.idx_q : c.idx_v) + static_cast<int>(k);
    columns.push_back({prefix(quantity) + model.jointName(i) + suffixes[k], index});
  }
  return columns;
}

/// Whether velocity coordinate k of joint i is a rotation (rad/s; its torque in N m).
bool angularVelocity(const Model<double>& model, int i, int k) {
  const JointType type = model.jointType(i);
  return type == JointType::Revolute || (type == JointType::FreeFlyer && k >= 3);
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

/// Where the states of joint i are drawn: q in [q_low, q_high] (a free-flyer: each of its
/// x, y, z; its orientation is a uniformly random rotation), each velocity in ±dq_max,
/// each acceleration in ±ddq_max.
struct SampleRange {
  double q_low, q_high, dq_max, ddq_max;
};

inline constexpr double kUnlimitedPosition = 3.141592653589793;  // ± this without position limits
inline constexpr double kDefaultSpeed = 2.0;                   // ± this without a velocity limit
inline constexpr double kAcceleration = 10.0;                  // ± this always
inline constexpr double kFreeFlyerPosition = 1.0;              // ± this for a free-flyer's x, y, z

/// The position range of joint i, if it has one: a lower limit below the upper one (either
/// may be infinite). A free-flyer has none, nor a mimic joint (its coordinate is its
/// source's).
std::optional<std::pair<double, double>> positionRange(const Model<double>& model, int i) {
  const auto& limits = model.limits(i);
  if (model.jointType(i) == JointType::FreeFlyer || model.mimic(i) || !limits || !(limits->lower < limits->upper)) {
    return std::nullopt;
  }
  return std::make_pair(limits->lower, limits->upper);
}

/// The velocity limit of joint i, if it has one (finite, positive). A free-flyer has none,
/// nor a mimic joint.
std::optional<double> velocityLimit(const Model<double>& model, int i) {
  const auto& limits = model.limits(i);
  if (model.jointType(i) == JointType::FreeFlyer || model.mimic(i) || !limits || !std::isfinite(limits->velocity) ||
      !(limits->velocity > 0)) {
    return std::nullopt;
  }
  return limits->velocity;
}

SampleRange sampleRange(const Model<double>& model, int i) {
  if (model.jointType(i) == JointType::FreeFlyer) {
    return {-kFreeFlyerPosition, kFreeFlyerPosition, kDefaultSpeed, kAcceleration};
  }
  SampleRange range{-kUnlimitedPosition, kUnlimitedPosition, kDefaultSpeed, kAcceleration};
  if (const auto position = positionRange(model, i)) {
    if (std::isfinite(position->first)) range.q_low = position->first;
    if (std::isfinite(position->second)) range.q_high = position->second;
  }
  if (const auto velocity = velocityLimit(model, i)) range.dq_max = *velocity;
  return range;
}

/// Draws joint i's coordinates of q (coordinates(i)) in `range`: one uniform value, or for
/// a free-flyer x, y, z uniform and a unit quaternion uniform over the rotations, from
/// three more uniform values (Shoemake's method, K. Shoemake, "Uniform random rotations",
/// Graphics Gems III, 1992).
void drawPosition(const Model<double>& model, int i, const SampleRange& range, Uniform& uniform, Eigen::VectorXd& q) {
  if (model.mimic(i)) return;
  const int k = model.coordinates(i).idx_q;
  if (model.jointType(i) != JointType::FreeFlyer) {
    q[k] = uniform(range.q_low, range.q_high);
    return;
  }
  for (int a = 0; a < 3; ++a) q[k + a] = uniform(range.q_low, range.q_high);
  const double u1 = uniform(0, 1), u2 = uniform(0, 1), u3 = uniform(0, 1);
  const double two_pi = 2 * kUnlimitedPosition;
  const double r1 = std::sqrt(1 - u1), r2 = std::sqrt(u1);
  q[k + 3] = r1 * std::sin(two_pi * u2);  // qx
  q[k + 4] = r1 * std::cos(two_pi * u2);  // qy
  q[k + 5] = r2 * std::sin(two_pi * u3);  // qz
  q[k + 6] = r2 * std::cos(two_pi * u3);  // qw
}

/// Per velocity coordinate, over the samples: the largest |τ_complete − τ_approximate|,
/// |τ_complete| and |τ_complete − τ_diagonal|, τ_diagonal being the diagonal-only armature
/// (armatureOffDiagonal).
struct Comparison {
  Eigen::VectorXd max_difference, max_complete, max_diagonal_difference;
  /// Whether Γᵀ diag(I_m) Γ has an off-diagonal entry: the diagonal-only armature is then
  /// another model than the usual one.
  bool armature_coupled = false;
};

/// The off-diagonal part O of A = Γᵀ diag(I_m) Γ (nv × nv; Γ = couplingMatrix, I_m each
/// rotor's axial inertia), the rotor spin's term of the usual model: in RotorModel::
/// Approximate each rotor r adds t_r = I_r θ̈_r, θ̈_r = γ_r · q̈, to the joints of its row,
/// γ_rj t_r to joint j, and nothing to its mount (docs/transmissions.md, "rnea"), so its
/// spin adds exactly Σ_r γ_r I_r γ_rᵀ q̈ = A q̈ to τ, the same for every q and q̇. A peer's
/// armature vector (Pinocchio's, Drake's, MuJoCo's) holds only A's diagonal, Σ_r I_r γ_rj²,
/// so its torque is τ_diagonal = τ_approximate − O q̈. O is zero when every row has one
/// entry (or the rows' cross terms cancel); then the two models are one.
Eigen::MatrixXd armatureOffDiagonal(const Model<double>& model) {
  const Eigen::MatrixXd gamma = couplingMatrix(model);  // rows: the rotors of model.tree()
  const std::vector<Rotor<double>>& rotors = model.tree().rotors();
  if (static_cast<std::size_t>(gamma.rows()) != rotors.size()) {
    throw Error("the coupling matrix has " + std::to_string(gamma.rows()) + " rows for " +
                std::to_string(rotors.size()) + " rotors");
  }
  Eigen::VectorXd inertia(gamma.rows());
  for (std::size_t r = 0; r < rotors.size(); ++r) inertia[static_cast<Eigen::Index>(r)] = rotors[r].axial_inertia;
  Eigen::MatrixXd off_diagonal = gamma.transpose() * inertia.asDiagonal() * gamma;
  off_diagonal.diagonal().setZero();
  return off_diagonal;
}

/// Draws each sample's q joint by joint in model order, then each velocity, then each
/// acceleration (in the order of q̇): for a model without a free-flyer, one value per joint
/// in each of the three passes.
Comparison compareRotorModels(const Model<double>& model, const std::vector<SampleRange>& ranges) {
  const int n = model.jointCount(), nv = model.nv();
  Data<double> data(model);
  Uniform uniform(info_seed);
  const Eigen::MatrixXd off_diagonal = armatureOffDiagonal(model);
  Comparison result{Eigen::VectorXd::Zero(nv), Eigen::VectorXd::Zero(nv), Eigen::VectorXd::Zero(nv),
                    (off_diagonal.array() != 0).any()};
  Eigen::VectorXd q(model.nq()), dq(nv), ddq(nv);
  for (int sample = 0; sample < info_samples; ++sample) {
    for (int i = 1; i <= n; ++i) drawPosition(model, i, ranges[i - 1], uniform, q);
    for (const auto& [v, range] : {std::pair{&dq, &SampleRange::dq_max}, std::pair{&ddq, &SampleRange::ddq_max}}) {
      for (int i = 1; i <= n; ++i) {
        const JointCoordinates& c = model.coordinates(i);
        const double bound = ranges[i - 1].*range;
        for (int k = 0; k < c.nv; ++k) (*v)[c.idx_v + k] = uniform(-bound, bound);
      }
    }
    const Eigen::VectorXd complete = rnea(model, data, q, dq, ddq, RotorModel::Complete);
    const Eigen::VectorXd& approximate = rnea(model, data, q, dq, ddq, RotorModel::Approximate);
    result.max_difference = result.max_difference.cwiseMax((complete - approximate).cwiseAbs());
    result.max_complete = result.max_complete.cwiseMax(complete.cwiseAbs());
    const Eigen::VectorXd diagonal = approximate - off_diagonal * ddq;
    result.max_diagonal_difference = result.max_diagonal_difference.cwiseMax((complete - diagonal).cwiseAbs());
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
        const JointCoordinates& c = model.coordinates(i);
        bounds_.push_back({i, c.idx_q, c.idx_v, range ? range->first : -kInfinity, range ? range->second : kInfinity,
                           velocity.value_or(kInfinity)});
      }
    }
  }

  /// The row of `line` with positions q and velocities dq (of the whole model).
  void check(int line, const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
    for (const Bound& bound : bounds_) {
      const double position = q[bound.idx_q], velocity = dq[bound.idx_v];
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
    int joint, idx_q, idx_v;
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

/// Warns about the joints not read (not in `read`) whose position in `q` is outside their
/// limits: `held[i]` if a --hold set joint i, else it is at 0 by default.
void warnHeldOutsideLimits(const Model<double>& model, const std::vector<int>& read, const Eigen::VectorXd& q,
                           const std::vector<bool>& held, std::ostream& warnings) {
  for (int i = 1; i <= model.jointCount(); ++i) {
    const auto range = positionRange(model, i);
    if (!range || std::find(read.begin(), read.end(), i) != read.end()) continue;
    const double position = q[model.coordinates(i).idx_q];
    if (position >= range->first && position <= range->second) continue;
    const std::string limits = rangeText(range->first, range->second, model.jointType(i));
    const std::string& name = model.jointName(i);
    warn(warnings, held[i] ? "--hold: joint '" + name + "' is held at " + text(position) + ", outside its limits " +
                                 limits
                           : "--joints: joint '" + name + "', not in --joints, is held at 0, outside its limits " +
                                 limits + " (--hold " + name + "=VALUE holds it elsewhere)");
  }
}

/// The configuration every row starts from: the --hold values of the joints that are not
/// read (`read`: their numbers), 0 where no --hold gives one, and a free-flyer not read at
/// the neutral pose (0 0 0 0 0 0 1). Warns about a group state's ignored joints and about
/// held positions outside the joint limits.
Eigen::VectorXd heldPositions(const TorquesRequest& request, const Model<double>& model,
                              const urdf::LoadReport& report, const std::vector<int>& read, std::ostream& warnings) {
  Eigen::VectorXd q = neutral(model);
  if (!request.holds.empty() && !request.joints) {
    throw UsageError("torques",
                     "--hold needs --joints: without it every joint is read from " + statesName(request.states_path));
  }
  const std::map<std::string, int> numbers = jointNumbers(model);
  const auto isRead = [&read](int i) { return std::find(read.begin(), read.end(), i) != read.end(); };
  const auto isFreeFlyer = [&](const std::string& name) {
    const auto found = numbers.find(name);
    return found != numbers.end() && model.jointType(found->second) == JointType::FreeFlyer;
  };
  std::vector<bool> held(model.jointCount() + 1, false);
  std::vector<std::string> unknown;
  for (const Hold& hold : request.holds) {
    if (!hold.value) {
      const urdf::GroupState& state = groupState(request.model, report, hold.name);
      std::vector<std::string> not_moving, free_flyers;
      for (const std::string& joint : state.ignored) (isFreeFlyer(joint) ? free_flyers : not_moving).push_back(joint);
      for (const auto& [joint, value] : state.values) {
        if (isFreeFlyer(joint)) free_flyers.push_back(joint);
      }
      if (!not_moving.empty()) {
        warn(warnings, request.model.options.srdf + ": group state '" + state.name + "' names joints that are not " +
                           "moving joints of " + request.model.path + ", ignored: " + quotedList(not_moving));
      }
      if (!free_flyers.empty()) {
        warn(warnings, request.model.options.srdf + ": group state '" + state.name + "' sets the free-flyer " +
                           quotedList(free_flyers) + ": ignored (--hold does not hold the floating base; " +
                           (isRead(numbers.at(free_flyers.front())) ? "its columns give its pose)"
                                                                     : "it stays at the neutral pose)"));
      }
      for (const auto& [joint, value] : state.values) {
        const int i = numbers.at(joint);
        if (isRead(i) || model.jointType(i) == JointType::FreeFlyer) continue;  // its column in STATES.csv gives it
        q[model.coordinates(i).idx_q] = value;
        held[i] = true;
      }
      continue;
    }
    const auto found = numbers.find(hold.name);
    if (found == numbers.end()) {
      unknown.push_back(hold.name);
    } else if (model.jointType(found->second) == JointType::FreeFlyer) {
      throw UsageError("torques", "--hold: joint '" + hold.name + "' is a free-flyer: one value cannot set its " +
                                      "pose (x y z qx qy qz qw); list it in --joints to read its pose from " +
                                      statesName(request.states_path) + ", or leave it out to hold it at the " +
                                      "neutral pose 0 0 0 0 0 0 1 with zero velocity and acceleration");
    } else if (isRead(found->second)) {
      throw UsageError("torques", "--hold: joint '" + hold.name + "' is also in --joints (its values come from " +
                                      statesName(request.states_path) + ")");
    } else {
      q[model.coordinates(found->second).idx_q] = *hold.value;
      held[found->second] = true;
    }
  }
  if (!unknown.empty()) throw notJoints("torques", "--hold", unknown, model, request.model.path);
  warnHeldOutsideLimits(model, read, q, held, warnings);
  return q;
}

// ---- Motor torques, for `torques --motor-torques` ------------------------------------

/// The motor torque map of `model`, made before any output: an Error naming the joints
/// where the motors cannot give the joint torques (which depends on the model only, not on
/// the row).
MotorTorqueMap<double> motorTorqueMap(const Model<double>& model, const std::string& path) {
  try {
    return MotorTorqueMap<double>(model);
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what(), prefix = "motorTorques: ";
    throw Error(path + ": --motor-torques: " + (message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message));
  }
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

/// How far from 1 the norm of a free-flyer's quaternion may be: within it the quaternion is
/// used as given (the library normalises it), beyond it the row is refused.
inline constexpr double kQuaternionTolerance = 1e-6;

/// Refuses the row of `line` of `source` if the quaternion (qx, qy, qz, qw) of free-flyer
/// i in q has a norm off 1 by more than kQuaternionTolerance.
void checkQuaternion(const Model<double>& model, int i, const Eigen::VectorXd& q, const std::string& source, int line) {
  const double norm = q.segment<4>(model.coordinates(i).idx_q + 3).stableNorm();
  if (std::abs(norm - 1) <= kQuaternionTolerance) return;
  char value[32];
  std::snprintf(value, sizeof value, "%.10g", norm);
  throw csv::Error(source + ":" + std::to_string(line) + ": joint '" + model.jointName(i) +
                   "': the quaternion (qx, qy, qz, qw) has norm " + value + ", not 1 (off by more than 1e-6)");
}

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

/// `paragraph` broken into lines of at most `width` characters at its spaces (a longer
/// word stays whole), each line ended by '\n'. A '~' is a space that does not break.
std::string wrapped(const std::string& paragraph, std::size_t width = 92) {
  std::string out, line;
  std::size_t start = 0;
  while (start < paragraph.size()) {
    std::size_t end = paragraph.find(' ', start);
    if (end == std::string::npos) end = paragraph.size();
    const std::string word = paragraph.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  if (!line.empty()) out += line + "\n";
  std::replace(out.begin(), out.end(), '~', ' ');
  return out;
}

/// `text` with its spaces made '~', for wrapped(): kept on one line.
std::string unbroken(std::string text) {
  std::replace(text.begin(), text.end(), ' ', '~');
  return text;
}

/// The first lines of `info`: the model, its base (fixed or floating) and its gravity.
void printModelLine(const ModelRequest& request, const Model<double>& model, const urdf::LoadReport& report,
                    std::ostream& out) {
  const int n = model.jointCount();
  const std::string& base = model.linkName(0);
  out << "Model " << request.path << ": " << n << " moving joints";
  if (!model.hasFloatingBase()) {
    out << ", fixed base: link '" << base << "', gravity " << text(model.gravity()) << " m/s^2 in the base frame\n";
    if (report.fixed_root_mass > 0) {
      out << wrapped(unbroken("The model is fixed at link '" + base + "':") + " " +
                     unbroken("its " + text(report.fixed_root_mass) + " kg") + " (the inertial of '" + base +
                     "' and of the links fixed to it) do not move. " + unbroken("--floating-base") +
                     " puts it on a free-flyer joint, free to move.");
    }
    out << "\n";
    return;
  }
  const std::string& trunk = model.linkName(1);
  const auto columns = [&model](Quantity quantity) {
    const std::vector<JointColumn> all = jointColumns(model, 1, quantity);
    return all.front().name + " ... " + all.back().name;
  };
  out << " (nq = " << model.nq() << " coordinates, nv = " << model.nv() << " velocities), gravity "
      << text(model.gravity()) << " m/s^2 in the world frame (link '" << base << "')\n"
      << "floating base: free-flyer '" << model.jointName(1) << "' from '" << base << "' to link '" << trunk << "'\n"
      << wrapped("Its q, columns " + columns(Quantity::Position) + ": x y z, the origin of '" + trunk +
                 "' in the world frame (m), and qx qy qz qw, the unit quaternion of its orientation (from its frame "
                 "to the world's). Its dq, columns " + columns(Quantity::Velocity) +
                 ", and ddq (the same names): vx vy vz, the velocity of the origin of '" + trunk +
                 "' (m/s), and wx wy wz, its angular velocity (rad/s), both in the frame of '" + trunk +
                 "', and their time derivatives. Its tau, columns " + columns(Quantity::Torque) +
                 ": the force (N) and the moment about the origin of '" + trunk + "' (N m) on '" + trunk +
                 "', in its frame.")
      << "\n";
}

/// The Rotors table of `info`: every rotor with its coupling row, then a line for each joint
/// that no row names.
void printRotors(const Model<double>& model, std::ostream& out) {
  out << "\nRotors: each rotor's coupling row, joint:ratio (motor turns per joint unit; for a single\n"
         "joint, its gear ratio k_r); axial and transverse inertia I_m, I_t in kg m^2, mass in kg;\n"
         "centre (m) and spin axis in the frame of the mount link. Rotor body 'added': its mass and\n"
         "I_t are added to the mount's augmented link; 'in link': already in the mount link's inertial.\n";
  TextTable rotors({"#", "rotor", "coupling", "I_m", "I_t", "mass", "mount", "centre", "axis", "rotor body"});
  std::vector<bool> driven(model.jointCount() + 1, false);
  for (std::size_t r = 0; r < model.rotors().size(); ++r) {
    const Rotor<double>& rotor = model.rotors()[r];
    std::string row;
    for (const CouplingTerm<double>& term : rotor.coupling) {
      row += (row.empty() ? "" : " ") + model.jointName(term.joint) + ":" + text(term.ratio);
      driven[term.joint] = true;
    }
    rotors.add({std::to_string(r + 1), rotor.name, row, text(rotor.axial_inertia), text(rotor.transverse_inertia),
                text(rotor.mass), model.linkName(rotor.mount), text(*rotor.center), text(*rotor.axis),
                rotor.rigid_body_in_mount_inertial ? "in link" : "added"});
  }
  for (int i = 1; i <= model.jointCount(); ++i) {
    if (!driven[i]) rotors.add({"-", "no rotor", model.jointName(i)});
  }
  rotors.print(out);
}

}  // namespace

void info(const ModelRequest& request, std::ostream& out, std::ostream& warnings) {
  urdf::LoadReport report;
  const Model<double> model = load(request, report, warnings);
  const int n = model.jointCount();
  printModelLine(request, model, report, out);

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
  for (int i = 1; i <= n; ++i) {
    if (const auto& mimic = model.mimic(i)) {
      out << "Mimic joint '" << model.jointName(i) << "' follows '" << model.jointName(mimic->source)
          << "': q = " << text(mimic->multiplier) << " q_" << model.jointName(mimic->source) << " + "
          << text(mimic->offset) << " (no columns of its own)\n";
    }
  }
  printDynamics(model, report, out);
  if (!request.options.srdf.empty()) printGroupStates(request.options.srdf, report, out);

  printRotors(model, out);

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
  // The diagonal-only armature's columns only where it differs from the usual model, when
  // Γᵀ diag(I_m) Γ has an off-diagonal entry (a row of several entries): else they would
  // repeat the usual model's, and the heading's "diagonal armature" says it is both.
  const bool coupled = comparison.armature_coupled;
  const bool several_entries = std::any_of(model.rotors().begin(), model.rotors().end(),
                                           [](const Rotor<double>& rotor) { return rotor.coupling.size() > 1; });
  // The sampling, as the rows of several entries word it (wrapped).
  const std::string sampled =
      " against the complete one, over " + std::to_string(info_samples) + " random states (seed " +
      std::to_string(info_seed) +
      "), each coordinate uniform in its range: q within the joint limits (+-pi where there are none), "
      "dq within +-velocity limit (+-" + text(kDefaultSpeed) + " where there is none), ddq within +-" +
      text(kAcceleration) + ". tau in N m (revolute) or N (prismatic); ";
  if (several_entries && !coupled) {
    out << "\n"
        << wrapped("Usual model (rotors as armature: Gamma^T diag(I_m) Gamma added to B; diagonal here, the cross "
                   "terms of the coupling rows cancelling, so it is also what a peer's armature vector holds)" +
                   sampled + "ratio: the first maximum over the second.");
  } else if (!coupled) {
    out << "\nUsual model (rotors as diagonal armature k_r^2 I_m) against the complete one, over "
        << info_samples << "\nrandom states (seed " << info_seed
        << "), each coordinate uniform in its range: q within the joint limits\n(+-pi where there are none), "
           "dq within +-velocity limit (+-"
        << text(kDefaultSpeed) << " where there is none), ddq\nwithin +-" << text(kAcceleration)
        << ". tau in N m (revolute) or N (prismatic); ratio: the first maximum over the second.\n";
  } else {
    out << "\n"
        << wrapped("Usual model (rotors as armature: Gamma^T diag(I_m) Gamma added to B, k_r^2 I_m for a gear) and "
                   "the diagonal-only armature (only the diagonal of Gamma^T diag(I_m) Gamma, sum_r I_r gamma_rj^2 "
                   "per joint, what a peer's armature vector holds: Pinocchio, Drake, MuJoCo; tau_diagonal = "
                   "tau_usual - (its off-diagonal part) ddq)" +
                   sampled + "each ratio: the maximum before it over max|tau_complete|.");
  }
  if (model.hasFloatingBase()) {
    const std::vector<std::string>& forces = columnSuffixes(JointType::FreeFlyer, Quantity::Torque);
    const std::string& name = model.jointName(1);
    out << wrapped("The free-flyer '" + name + "': x, y, z within +-" + text(kFreeFlyerPosition) +
                   " m, its orientation a uniformly random rotation (a random unit quaternion), each of its six "
                   "velocities within +-" + text(kDefaultSpeed) + " (m/s, rad/s) and accelerations within +-" +
                   text(kAcceleration) + "; one row for each of its six torque coordinates, " + name + forces[0] +
                   " " + name + forces[1] + " " + name + forces[2] + " (force, N) and " + name + forces[3] + " " +
                   name + forces[4] + " " + name + forces[5] + " (moment about the origin of '" +
                   model.linkName(1) + "', N m), in the frame of '" + model.linkName(1) + "'.");
  }
  std::vector<std::string> heading{"#",   "joint", "q", "dq", "ddq", "max|tau_complete - tau_usual|", "max|tau_complete|",
                                   "ratio"};
  if (coupled) heading.insert(heading.end(), {"max|tau_complete - tau_diagonal|", "ratio"});
  TextTable compared(heading);
  for (int i = 1; i <= n; ++i) {
    const SampleRange& range = ranges[i - 1];
    const JointType type = model.jointType(i);
    const JointCoordinates& c = model.coordinates(i);
    const std::vector<std::string>& suffixes = columnSuffixes(type, Quantity::Torque);
    for (int k = 0; k < c.nv; ++k) {
      const bool angular = angularVelocity(model, i, k);
      const double difference = comparison.max_difference[c.idx_v + k], complete = comparison.max_complete[c.idx_v + k];
      const std::string q = type == JointType::FreeFlyer && k >= 3
                                ? std::string("random rotation")
                                : "[" + text(range.q_low) + ", " + text(range.q_high) + "] " + unit(angular, "");
      std::vector<std::string> row{std::to_string(i), model.jointName(i) + suffixes.at(static_cast<std::size_t>(k)), q,
                                   "+-" + text(range.dq_max) + " " + unit(angular, "/s"),
                                   "+-" + text(range.ddq_max) + " " + unit(angular, "/s^2"), text(difference),
                                   text(complete), complete > 0 ? percent(difference / complete) : "-"};
      if (coupled) {
        const double diagonal = comparison.max_diagonal_difference[c.idx_v + k];
        row.insert(row.end(), {text(diagonal), complete > 0 ? percent(diagonal / complete) : "-"});
      }
      compared.add(std::move(row));
    }
  }
  compared.print(out);
}

void stateTemplate(const TemplateRequest& request, std::ostream& out, std::ostream& warnings) {
  urdf::LoadReport report;
  const Model<double> model = load(request.model, report, warnings);
  const std::vector<int> joints = selectJoints("template", model, request.model.path, request.joints);
  const Eigen::VectorXd q = neutral(model);
  std::vector<std::string> header{"t"}, row{"0"};
  for (const Quantity quantity : kStateQuantities) {
    for (const int i : joints) {
      const auto range = positionRange(model, i);
      for (const JointColumn& column : jointColumns(model, i, quantity)) {
        header.push_back(column.name);
        double value = 0;
        if (quantity == Quantity::Position) {
          value = range ? std::clamp(q[column.index], range->first, range->second) : q[column.index];
        }
        std::string cell;
        appendExact(cell, value);
        row.push_back(cell);
      }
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
  const int nv = model.nv();
  const std::vector<int> read = selectJoints("torques", model, request.model.path, request.joints);
  std::array<Eigen::VectorXd, 3> state{heldPositions(request, model, report, read, warnings), Eigen::VectorXd::Zero(nv),
                                       Eigen::VectorXd::Zero(nv)};
  std::optional<MotorTorqueMap<double>> motor_torques;
  if (request.motor_torques) motor_torques.emplace(motorTorqueMap(model, request.model.path));

  std::ifstream file;
  csv::Reader reader(openStates(request.states_path, standard_input, file), statesName(request.states_path));
  for (int i = 1; i <= model.jointCount(); ++i) {
    if (!model.mimic(i)) continue;
    for (const char* prefix : {"q:", "dq:", "ddq:"}) {
      if (reader.find(prefix + model.jointName(i))) {
        warn(warnings, reader.source() + ": column '" + prefix + model.jointName(i) + "' is ignored: joint '" +
                           model.jointName(i) + "' is a mimic joint of '" + model.jointName(model.mimic(i)->source) +
                           "' and follows it");
      }
    }
  }
  // Per quantity (q, dq, ddq), the cells of the joints read, in model order: the column of
  // STATES.csv and the index in the state vector.
  struct Cell {
    std::size_t column;
    int index;
  };
  std::array<std::vector<Cell>, 3> cells;
  for (std::size_t k = 0; k < kStateQuantities.size(); ++k) {
    for (const int i : read) {
      for (const JointColumn& column : jointColumns(model, i, kStateQuantities[k])) {
        cells[k].push_back({reader.column(column.name), column.index});
      }
    }
  }
  std::vector<int> free_flyers;  // read, their quaternions checked in every row
  for (const int i : read) {
    if (model.jointType(i) == JointType::FreeFlyer) free_flyers.push_back(i);
  }
  const std::optional<std::size_t> time = reader.find("t");

  // The torques written: tau, or with --motor-torques a free-flyer's six then τ_m.
  const int first = model.hasFloatingBase() ? 6 : 0;
  Eigen::VectorXd values(request.motor_torques ? first + static_cast<int>(model.rotors().size()) : nv);
  std::vector<std::string> fields;
  std::vector<int> output;  // the index in `values` of each output column
  if (time) fields.push_back("t");
  for (int i = 1; i <= model.jointCount(); ++i) {
    for (const JointColumn& column : jointColumns(model, i, Quantity::Torque)) {
      if (request.motor_torques && column.index >= first) continue;
      fields.push_back(column.name);
      output.push_back(column.index);
    }
  }
  if (request.motor_torques) {
    for (std::size_t r = 0; r < model.rotors().size(); ++r) {
      const std::string name = prefix(Quantity::Torque) + model.rotors()[r].name;
      if (std::find(fields.begin(), fields.end(), name) != fields.end()) {
        throw Error(request.model.path + ": --motor-torques: two columns would be named '" + name +
                    "' (rotor " + std::to_string(r + 1) + " and an earlier rotor or the free-flyer's torque)");
      }
      fields.push_back(name);
      output.push_back(first + static_cast<int>(r));
    }
  }
  write(out, csvLine(fields));

  Data<double> data(model);
  LimitCheck limits(model, read);
  csv::Row row;
  std::string line;
  long rows = 0;
  while (reader.next(row)) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      for (const Cell& cell : cells[k]) state[k][cell.index] = reader.number(row, cell.column);
    }
    for (const int i : free_flyers) checkQuaternion(model, i, state[0], reader.source(), row.line);
    limits.check(row.line, state[0], state[1]);
    const Eigen::VectorXd& tau = rnea(model, data, state[0], state[1], state[2], request.rotor_model);
    if (motor_torques) {
      values.head(first) = tau.head(first);
      values.tail(values.size() - first) = (*motor_torques)(tau);
    } else {
      values = tau;
    }
    if (!values.allFinite()) {
      throw Error(reader.source() + ":" + std::to_string(row.line) + ": the torques are not finite numbers");
    }
    line.clear();
    if (time) {
      csv::appendQuoted(line, row.fields[*time]);
      line += ',';
    }
    for (std::size_t j = 0; j < output.size(); ++j) {
      if (j > 0) line += ',';
      appendExact(line, values[output[j]]);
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
