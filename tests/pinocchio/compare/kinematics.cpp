// The frames and centroidal quantities of the Pinocchio cross-check (see compare.cpp):
// geardyn's frame kinematics (frames.hpp) and centre of mass and centroidal momentum
// (centroidal.hpp) against Pinocchio's, on the model without rotors, and the complete
// model's centroidal momentum against the extended tree's.
#include "common.hpp"

#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>

namespace geardyn_pinocchio {
namespace {

const pin::ReferenceFrame kFrames[] = {pin::LOCAL, pin::WORLD, pin::LOCAL_WORLD_ALIGNED};
const char* const kFrameNames[] = {"LOCAL", "WORLD", "LOCAL_WORLD_ALIGNED"};

// The centre of mass, its Jacobian and the centroidal momentum and its matrix of the model
// without rotors; the complete model's against the extended tree without the rotors on
// link 0.
void compareCentroidal(const Models& m, const Mapping& map, const Sample& s, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v, const Eigen::VectorXd& a, const pin::Model& model, pin::Data& data,
                       Comparisons& out) {
  const Eigen::Index nv = model.nv;
  pin::centerOfMass(model, data, q, v, a);
  Eigen::VectorXd com(9);
  com << data.com[0], data.vcom[0], data.acom[0];
  const Eigen::VectorXd& g_com = entry(s, "com", 9);
  out.add("centerOfMass c", g_com.head(3), com.head(3));
  out.add("centerOfMass dc (vcom)", g_com.segment(3, 3), com.segment(3, 3));
  out.add("centerOfMass ddc (acom)", g_com.tail(3), com.tail(3));
  out.add("centerOfMassJacobian (Jcom)", matrixEntry(s, "Jcom", 3, nv),
          toGeardynColumns(map, pin::jacobianCenterOfMass(model, data, q)));
  out.add("centroidalMomentum (hg)", entry(s, "hg", 6), pin::computeCentroidalMomentum(model, data, q, v).toVector());
  out.add("centroidalMomentumMatrix (Ag)", matrixEntry(s, "Ag", 6, nv),
          toGeardynColumns(map, pin::computeCentroidalMap(model, data, q)));

  {
    const pin::Model& ext = m.moving.model;
    pin::Data ext_data(ext);
    const Eigen::VectorXd q_ext = m.moving.configuration(m.tree, m.moving_bodies, m.tree_map.configuration(q, m.tree.nq));
    const Eigen::VectorXd v_ext = m.moving.P * v;
    out.add("Complete centroidalMomentum vs extended tree", entry(s, "hg_complete", 6),
            pin::computeCentroidalMomentum(ext, ext_data, q_ext, v_ext).toVector());
    const Eigen::MatrixXd Ag = pin::computeCentroidalMap(ext, ext_data, q_ext) * m.moving.P;
    out.add("Complete centroidalMomentumMatrix vs extended tree Ag P", matrixEntry(s, "Ag_complete", 6, nv),
            toGeardynColumns(map, Ag));
    out.add("Complete centerOfMass vs extended tree", entry(s, "com_complete", 3), pin::centerOfMass(ext, ext_data, q_ext));
  }
}

// Every frame's placement, velocity, accelerations, Jacobian and its time variation, in
// the three reference frames. With mimic joints, the time variation is Pinocchio's tree's,
// dJ_tree P (P constant): its mimic model's differs (reported, not held to the tolerance).
void frames(const Models& m, const Mapping& map, const std::vector<pin::FrameIndex>& frame_ids, const Sample& s,
            const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a, const pin::Model& model,
            pin::Data& data, Comparisons& out) {
  const Eigen::Index nv = model.nv;
  pin::forwardKinematics(model, data, q, v, a);
  pin::updateFramePlacements(model, data);
  for (size_t k = 0; k < frame_ids.size(); ++k) {
    const pin::FrameIndex f = frame_ids[k];
    const std::string index = " " + std::to_string(k);
    Eigen::VectorXd pose(12);
    const pin::SE3& oMf = data.oMf[f];
    pose << Eigen::Map<const Eigen::Matrix<double, 9, 1>>(Eigen::Matrix3d(oMf.rotation().transpose()).data()),
        oMf.translation();
    out.add("framePlacement", entry(s, "fp" + index, 12), pose);
    const Eigen::VectorXd& fv = entry(s, "fv" + index, 18);
    const Eigen::VectorXd& fa = entry(s, "fa" + index, 18);
    const Eigen::VectorXd& fac = entry(s, "fac" + index, 18);
    for (int r = 0; r < 3; ++r) {
      const std::string rf = std::string(" ") + kFrameNames[r];
      out.add("frameVelocity" + rf, fv.segment(6 * r, 6), pin::getFrameVelocity(model, data, f, kFrames[r]).toVector());
      out.add("frameAcceleration" + rf, fa.segment(6 * r, 6),
              pin::getFrameAcceleration(model, data, f, kFrames[r]).toVector());
      out.add("frameClassicalAcceleration" + rf, fac.segment(6 * r, 6),
              pin::getFrameClassicalAcceleration(model, data, f, kFrames[r]).toVector());
    }
  }
  // Pinocchio 4.1's getFrameJacobian crashes on a model without moving joints (nv = 0,
  // hector's and iris_simple's); geardyn's Jacobians are 6 x 0 there, nothing to compare.
  if (nv == 0) return;
  pin::Data::Matrix6x J(6, nv);
  pin::computeJointJacobians(model, data, q);
  pin::updateFramePlacements(model, data);
  for (size_t k = 0; k < frame_ids.size(); ++k) {
    const Eigen::MatrixXd fJ = matrixEntry(s, "fJ " + std::to_string(k), 18, nv);
    for (int r = 0; r < 3; ++r) {
      J.setZero();
      pin::getFrameJacobian(model, data, frame_ids[k], kFrames[r], J);
      out.add(std::string("frameJacobian ") + kFrameNames[r], fJ.middleRows(6 * r, 6), toGeardynColumns(map, J));
    }
  }
  pin::computeJointJacobiansTimeVariation(model, data, q, v);
  pin::Data tree_data(m.tree);
  pin::Data::Matrix6x J_tree(6, m.tree.nv);
  if (m.mimic) pin::computeJointJacobiansTimeVariation(m.tree, tree_data, m.tree_map.configuration(q, m.tree.nq), m.tree_map.P * v);
  for (size_t k = 0; k < frame_ids.size(); ++k) {
    const Eigen::MatrixXd fdJ = matrixEntry(s, "fdJ " + std::to_string(k), 18, nv);
    for (int r = 0; r < 3; ++r) {
      J.setZero();
      pin::getFrameJacobianTimeVariation(model, data, frame_ids[k], kFrames[r], J);
      const std::string label = std::string("frameJacobianTimeVariation ") + kFrameNames[r];
      if (!m.mimic) {
        out.add(label, fdJ.middleRows(6 * r, 6), toGeardynColumns(map, J));
        continue;
      }
      out.add(label + " vs pinocchio's mimic model (unsupported there)", fdJ.middleRows(6 * r, 6),
              toGeardynColumns(map, J), false);
      J_tree.setZero();
      pin::getFrameJacobianTimeVariation(m.tree, tree_data, m.tree_frame_ids.at(k), kFrames[r], J_tree);
      out.add(label + " vs pinocchio's tree dJ P", fdJ.middleRows(6 * r, 6), toGeardynColumns(map, J_tree * m.tree_map.P));
    }
  }
}

}  // namespace

void compareKinematics(const Models& m, const Mapping& map, const std::vector<pin::FrameIndex>& frame_ids,
                       const Sample& s, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                       Comparisons& out) {
  const pin::Model& model = m.plain;
  pin::Data data(model);
  // geardyn has no centre of mass for massless moving links (it throws; Pinocchio's is
  // NaN): the dump leaves the centroidal lines out then.
  if (s.count("com")) compareCentroidal(m, map, s, q, v, a, model, data, out);
  frames(m, map, frame_ids, s, q, v, a, model, data, out);
}

}  // namespace geardyn_pinocchio
