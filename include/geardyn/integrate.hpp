/// @file
/// A fixed-step integrator for simulations in examples and tests: fourth-order
/// Runge–Kutta on the state (q, q̇), with τ held over the step, on the model's manifold.
#pragma once

#include "geardyn/configuration.hpp"
#include "geardyn/dynamics.hpp"

namespace geardyn {

/// Advances (q, q̇) by one step h of q̈ = forwardDynamics(q, q̇, τ): classical RK4 (four
/// forward dynamics calls) for revolute and prismatic coordinates, and its Lie-group form
/// for a free-flyer (Runge–Kutta–Munthe-Kaas: the stages move q by integrate, in
/// exponential coordinates about q, with detail::dexpInverse), so that the quaternion stays
/// of unit norm and the step is of fourth order. Energy is not conserved exactly but
/// drifts by O(h⁴) (tests/dynamics_test.cpp measures it).
template <class Scalar>
void rungeKutta4Step(const Model<Scalar>& model, Data<Scalar>& data, VectorX<Scalar>& q, VectorX<Scalar>& dq,
                     const VectorX<Scalar>& tau, const Scalar& h, RotorModel rotor_model = RotorModel::Complete) {
  auto acceleration = [&](const VectorX<Scalar>& position, const VectorX<Scalar>& velocity) {
    return VectorX<Scalar>(forwardDynamics(model, data, position, velocity, tau, rotor_model));
  };
  // Stage s: exponential coordinates φ_s about q, velocity v_s; k_s = dexp⁻¹_φs(v_s) = φ̇_s.
  const Scalar half = h / Scalar(2);
  const VectorX<Scalar> a1 = acceleration(q, dq);
  const VectorX<Scalar>& k1 = dq;
  const VectorX<Scalar> phi2 = half * k1, v2 = dq + half * a1;
  const VectorX<Scalar> a2 = acceleration(integrate(model, q, phi2), v2);
  const VectorX<Scalar> k2 = detail::dexpInverse(model, phi2, v2);
  const VectorX<Scalar> phi3 = half * k2, v3 = dq + half * a2;
  const VectorX<Scalar> a3 = acceleration(integrate(model, q, phi3), v3);
  const VectorX<Scalar> k3 = detail::dexpInverse(model, phi3, v3);
  const VectorX<Scalar> phi4 = h * k3, v4 = dq + h * a3;
  const VectorX<Scalar> a4 = acceleration(integrate(model, q, phi4), v4);
  const VectorX<Scalar> k4 = detail::dexpInverse(model, phi4, v4);
  q = integrate(model, q, VectorX<Scalar>(h / Scalar(6) * (k1 + Scalar(2) * k2 + Scalar(2) * k3 + k4)));
  dq += h / Scalar(6) * (a1 + Scalar(2) * a2 + Scalar(2) * a3 + a4);
}

}  // namespace geardyn
