// What both translation units of the Pinocchio side share (compare.cpp runs the cases,
// kinematics.cpp compares the frames and centroidal quantities; two units, so that
// building them, which instantiates much of Pinocchio, takes two cores).
#pragma once

#include "geardyn_pinocchio/extended_tree.hpp"

#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace geardyn_pinocchio {

namespace pin = pinocchio;

[[noreturn]] inline void fail(const std::string& message) { throw std::runtime_error(message); }

// Every numeric line of a sample, by key ("q", "tau_rigid", "M_complete", "fv 3", ...).
using Sample = std::map<std::string, Eigen::VectorXd>;

// A sample's vector `key`, checked to have `size` entries.
inline const Eigen::VectorXd& entry(const Sample& s, const std::string& key, Eigen::Index size) {
  const auto it = s.find(key);
  if (it == s.end()) fail("geardyn-pinocchio-dump: sample without '" + key + "'");
  if (it->second.size() != size) {
    fail("geardyn-pinocchio-dump: '" + key + "' has " + std::to_string(it->second.size()) + " numbers, expected " +
         std::to_string(size));
  }
  return it->second;
}

// A sample's matrix `key`, printed row by row.
inline Eigen::MatrixXd matrixEntry(const Sample& s, const std::string& key, Eigen::Index rows, Eigen::Index cols) {
  const Eigen::VectorXd& v = entry(s, key, rows * cols);
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data(), rows, cols);
}

// geardyn's joints in Pinocchio's model, by name: ids[i-1] is geardyn joint i, v[k] is
// where geardyn's velocity k sits in Pinocchio's. Checked: the same joints (names, count,
// kinds, velocities). Pinocchio numbers joints depth-first too, but orders a link's
// children by joint name (urdfdom keeps joints in a std::map), geardyn by document order:
// only names are compared, never indices.
struct Mapping {
  std::vector<pin::JointIndex> ids;
  std::vector<int> v;
  bool reordered = false;
};

inline Eigen::VectorXd toGeardynVelocity(const Mapping& map, const Eigen::VectorXd& v) {
  Eigen::VectorXd out(v.size());
  for (Eigen::Index k = 0; k < v.size(); ++k) out[k] = v[map.v[k]];
  return out;
}

// A matrix's columns (and with `rows`, its rows too) in geardyn's velocity order.
inline Eigen::MatrixXd toGeardynColumns(const Mapping& map, const Eigen::MatrixXd& m, bool rows = false) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    for (Eigen::Index r = 0; r < m.rows(); ++r) out(r, c) = m(rows ? map.v[r] : r, map.v[c]);
  }
  return out;
}

// |v|∞, 0 for an empty vector (a model without moving joints).
inline double maxAbs(const Eigen::MatrixXd& v) { return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>(); }

struct Comparison {
  std::string label;
  bool required = true;     // false: reported, not held to the tolerance
  double max_relative = 0;  // max of |Δ|∞ / max(|Pinocchio|∞, 1) (or another floor than 1)
  double max_absolute = 0;
  double max_value = 0;
  long count = 0;
};

// The comparisons of one case, in the order they were first made.
// A value that is not finite, on either side, fails its comparison (std::max would skip
// a NaN).
class Comparisons {
 public:
  // The error relative to max(|reference|∞, scale_floor).
  void add(const std::string& label, const Eigen::MatrixXd& geardyn, const Eigen::MatrixXd& reference,
           bool required = true, double scale_floor = 1.0) {
    if (geardyn.rows() != reference.rows() || geardyn.cols() != reference.cols()) {
      fail(label + ": geardyn's is " + std::to_string(geardyn.rows()) + "x" + std::to_string(geardyn.cols()) +
           ", Pinocchio's " + std::to_string(reference.rows()) + "x" + std::to_string(reference.cols()));
    }
    auto [it, added] = index_.emplace(label, list_.size());
    if (added) list_.push_back(Comparison{label, required});
    Comparison& c = list_[it->second];
    const bool finite = geardyn.allFinite() && reference.allFinite();
    const double absolute = finite ? maxAbs(geardyn - reference) : std::numeric_limits<double>::infinity();
    const double scale = std::max(finite ? maxAbs(reference) : 0.0, scale_floor);
    c.max_absolute = std::max(c.max_absolute, absolute);
    c.max_relative = std::max(c.max_relative, absolute / scale);
    c.max_value = std::max(c.max_value, maxAbs(reference));
    ++c.count;
  }
  const std::vector<Comparison>& list() const { return list_; }

 private:
  std::vector<Comparison> list_;
  std::map<std::string, size_t> index_;
};

// The Pinocchio models a case compares with, and their data.
struct Models {
  pin::Model plain, rotors, armature;
  std::vector<RotorBody> bodies;
  ExtendedTree extended;
  // The same without the rotors on link 0, for the centroidal quantities: geardyn leaves
  // them out of the robot's momentum (they do not move with it), as a tree without them.
  std::vector<RotorBody> moving_bodies;
  ExtendedTree moving;
};

// The kinematic comparisons of one sample (--frames; kinematics.cpp): every frame, and the
// centre of mass and centroidal momentum, of the model without rotors; the complete
// model's centroidal momentum against the extended tree's. q, v, a in Pinocchio's order.
void compareKinematics(const Models& m, const Mapping& map, const std::vector<pin::FrameIndex>& frame_ids,
                       const Sample& s, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                       Comparisons& out);

}  // namespace geardyn_pinocchio
