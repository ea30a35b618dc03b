// The error measure of the tests that compare against a reference.
#pragma once

#include <Eigen/Core>

#include <algorithm>

namespace geardyn_test {

/// ‖a − b‖max / max(‖b‖max, 1): the largest entry error relative to the largest entry of
/// b, absolute where b's entries are all below 1. Vectors and matrices alike.
template <class A, class B> double relativeError(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1.0);
}

}  // namespace geardyn_test
