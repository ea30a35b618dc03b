// What both translation units of the Pinocchio side share (compare.cpp runs the cases,
// kinematics.cpp compares the frames and centroidal quantities; two units, so that
// building them, which instantiates much of Pinocchio, takes two cores).
#pragma once

#include "geardyn_pinocchio/extended_tree.hpp"

#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>

#include <algorithm>
#include <cmath>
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

// Pinocchio's mimic joints (buildModel with mimic = true: JointModelMimic, no coordinate
// of its own, q_mimic = scaling q_mimicked + offset) against Pinocchio's model of the same
// file with every joint independent (mimic = false, "the tree"): q_tree from the mimic
// model's q, and v_tree = P v, joint by joint by name, with each JointModelMimic's scaling
// and offset. The identity when the model has no mimic joint.
struct TreeMap {
  struct Joint {
    int tree_q = 0, nq = 0;  // the joint's coordinates in the tree's q
    int q = 0;               // its own (a mimic joint: its mimicked joint's) in the model's q
    bool mimic = false;
    double scaling = 1, offset = 0;
  };
  std::vector<Joint> joints;
  Eigen::MatrixXd P;  // tree.nv x model.nv

  // q_tree; a continuous joint's (cos, sin) as an angle, scaled and shifted.
  Eigen::VectorXd configuration(const Eigen::VectorXd& q, Eigen::Index tree_nq) const {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(tree_nq);
    for (const Joint& j : joints) {
      if (!j.mimic) {
        out.segment(j.tree_q, j.nq) = q.segment(j.q, j.nq);
      } else if (j.nq == 1) {
        out[j.tree_q] = j.scaling * q[j.q] + j.offset;
      } else {  // nq == 2: a continuous joint following a continuous joint
        const double angle = j.scaling * std::atan2(q[j.q + 1], q[j.q]) + j.offset;
        out[j.tree_q] = std::cos(angle);
        out[j.tree_q + 1] = std::sin(angle);
      }
    }
    return out;
  }
};

inline TreeMap treeMap(const pin::Model& model, const pin::Model& tree) {
  if (model.nv > tree.nv || model.njoints != tree.njoints) fail("treeMap: the models are not of the same robot");
  TreeMap out;
  out.P = Eigen::MatrixXd::Zero(tree.nv, model.nv);
  for (pin::JointIndex t = 1; t < tree.joints.size(); ++t) {
    if (!model.existJointName(tree.names[t])) fail("treeMap: no joint '" + tree.names[t] + "' in the mimic model");
    const pin::JointIndex j = model.getJointId(tree.names[t]);
    TreeMap::Joint joint;
    joint.tree_q = tree.idx_qs[t];
    joint.nq = tree.nqs[t];
    joint.q = model.idx_qs[j];  // a mimic joint's: its mimicked joint's
    const auto* mimic = boost::get<pin::JointModelMimic>(&model.joints[j].toVariant());
    if (mimic) {
      joint.mimic = true;
      joint.scaling = mimic->scaling();
      joint.offset = mimic->offset();
      if (tree.nvs[t] != 1) fail("treeMap: mimic joint '" + tree.names[t] + "' has several velocities");
      out.P(tree.idx_vs[t], model.idx_vs[j]) = joint.scaling;
    } else {
      if (model.nqs[j] != tree.nqs[t] || model.nvs[j] != tree.nvs[t]) fail("treeMap: joint '" + tree.names[t] + "' differs");
      for (int k = 0; k < tree.nvs[t]; ++k) out.P(tree.idx_vs[t] + k, model.idx_vs[j] + k) = 1;
    }
    out.joints.push_back(joint);
  }
  return out;
}

// The Pinocchio models a case compares with, and their data.
struct Models {
  pin::Model plain, rotors, armature;
  // Pinocchio's same robot with every joint independent and the map onto it: `plain` itself
  // and the identity without mimic joints. The extended trees are built on it (their P
  // includes tree_map.P), and it computes what Pinocchio's mimic joints do not support
  // (aba; frameJacobianTimeVariation, which its mimic model gets wrong).
  pin::Model tree;
  TreeMap tree_map;
  std::vector<pin::FrameIndex> tree_frame_ids;
  bool mimic = false;  // plain has mimic joints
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
