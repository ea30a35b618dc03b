// rnea and the other hot paths allocate nothing on the heap: every malloc in this binary
// is counted.
#include "reference/random_robot.hpp"
#include "support/random_case.hpp"
#include "support/from_reference.hpp"
#include "support/wrist.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>

// Every heap allocation goes through malloc, calloc or realloc (Eigen calls malloc
// directly, operator new calls malloc): glibc lets the executable interpose them.
// AddressSanitizer (./run sanitize) and ThreadSanitizer bring their own allocator, which
// these definitions would bypass (ASan would then report every free as a bad free); under
// them the count comes from the sanitizer's allocation hook instead, which sees every
// allocation, new, malloc, calloc, realloc and aligned ones alike.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GEARDYN_TEST_SANITIZER_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define GEARDYN_TEST_SANITIZER_ALLOCATOR 1
#endif
#endif

namespace {
std::atomic<long> allocations{0};
}  // namespace

#ifdef GEARDYN_TEST_SANITIZER_ALLOCATOR
// From the sanitizers' <sanitizer/allocator_interface.h>, which GCC does not ship.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                          void (*free_hook)(const volatile void*));

namespace {
void countAllocation(const volatile void*, std::size_t) { ++allocations; }
void ignoreFree(const volatile void*) {}
const bool hooks_installed = __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree) != 0;
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

extern "C" void* malloc(std::size_t size) {
  ++allocations;
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  ++allocations;
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* pointer, std::size_t size) {
  ++allocations;
  return __libc_realloc(pointer, size);
}
#endif

namespace {

TEST(Allocation, CounterSeesAllocations) {
#ifdef GEARDYN_TEST_SANITIZER_ALLOCATOR
  ASSERT_TRUE(hooks_installed) << "the sanitizer refused the allocation hook";
#endif
  const long before = allocations.load();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(7);
  asm volatile("" : : "g"(v.data()) : "memory");  // keep the compiler from eliding the allocation
  EXPECT_GT(allocations.load(), before);
}

// A random model of `dof` joints (tests/reference/random_robot.hpp; rotors on any link
// with the given probability, else on the parent) and three random vectors: q, q̇ and a
// third (q̈ or τ).
struct Case {
  geardyn::Model<double> model;
  Eigen::VectorXd q, dq, third;
};

Case randomCase(unsigned seed, int dof, bool tree, double foreign_mount_probability, bool floating = false,
                double coupled_rotor_probability = 0.0, double mimic_probability = 0.0) {
  geardyn_test::CaseOptions options;
  options.seed = seed;
  options.robot.floating_base = floating;
  options.robot.dof = dof;
  options.robot.tree = tree;
  options.robot.foreign_mount_probability = foreign_mount_probability;
  options.robot.coupled_rotor_probability = coupled_rotor_probability;
  options.robot.mimic_probability = mimic_probability;
  options.q_scale = options.third_scale = 2.0;
  const geardyn_test::RandomCase c = geardyn_test::randomCase(options);
  return {geardyn_test::toModel(c.robot), c.q, c.dq, c.ddq};
}

// Ten calls of `call(rotor_model)`, which returns a checksum of its results, in each of the
// three rotor models: no heap allocation, and finite results.
template <class Call> void expectNoAllocation(const Call& call, const std::string& label = "") {
  for (const auto rotor_model :
       {geardyn::RotorModel::Complete, geardyn::RotorModel::Approximate, geardyn::RotorModel::Rigid}) {
    const long before = allocations.load();
    double checksum = 0;
    for (int repeat = 0; repeat < 10; ++repeat) checksum += call(rotor_model);
    EXPECT_EQ(allocations.load() - before, 0) << "mode " << static_cast<int>(rotor_model) << label;
    EXPECT_TRUE(std::isfinite(checksum)) << "mode " << static_cast<int>(rotor_model) << label;
  }
}

TEST(Allocation, RneaOnSevenJointsAllocatesNothing) {
  const Case c = randomCase(7, 7, true, 0.3);
  geardyn::Data<double> data(c.model);
  const geardyn::Wrenches<double> wrenches = geardyn::Wrenches<double>::Ones(6, 7);
  expectNoAllocation([&](geardyn::RotorModel rotor_model) {
    return geardyn::rnea(c.model, data, c.q, c.dq, c.third, rotor_model).sum() +
           geardyn::rnea(c.model, data, c.q, c.dq, c.third, wrenches, rotor_model).sum();
  });
}

TEST(Allocation, DynamicsOnSevenJointsAllocateNothing) {
  const Case c = randomCase(8, 7, false, 0.3);
  geardyn::Data<double> data(c.model);
  expectNoAllocation([&](geardyn::RotorModel rotor_model) {
    return geardyn::massMatrix(c.model, data, c.q, rotor_model).sum() +
           geardyn::forwardDynamics(c.model, data, c.q, c.dq, c.third, rotor_model).sum() +
           geardyn::nonlinearEffects(c.model, data, c.q, c.dq, rotor_model).sum() +
           geardyn::gravity(c.model, data, c.q).sum() + geardyn::kineticEnergy(c.model, data, c.q, c.dq, rotor_model) +
           geardyn::potentialEnergy(c.model, data, c.q);
  });
}

TEST(Allocation, CoriolisMatrixOnSevenJointsAllocatesNothing) {
  const Case c = randomCase(8, 7, true, 0.5);
  geardyn::Data<double> data(c.model);
  expectNoAllocation([&](geardyn::RotorModel rotor_model) {
    return geardyn::coriolisMatrix(c.model, data, c.q, c.dq, rotor_model).sum();
  });
}

TEST(Allocation, RegressorAllocatesNothing) {
  const Case c = randomCase(10, 8, true, 0.5);
  geardyn::Data<double> data(c.model);
  expectNoAllocation([&](geardyn::RotorModel rotor_model) {
    return geardyn::regressor(c.model, data, c.q, c.dq, c.third, rotor_model).sum();
  });
}

TEST(Allocation, AbaAllocatesNothing) {
  // Rotors on the parents (the plain articulated-body algorithm) and on any link (ports),
  // with and without external wrenches.
  for (const double foreign_mount_probability : {0.0, 0.7}) {
    const Case c = randomCase(9, 9, true, foreign_mount_probability);
    geardyn::Data<double> data(c.model);
    EXPECT_EQ(data.aba_workspace.port_joint.empty(), foreign_mount_probability == 0.0);
    const geardyn::Wrenches<double> wrenches = geardyn::Wrenches<double>::Ones(6, 9);
    expectNoAllocation(
        [&](geardyn::RotorModel rotor_model) {
          return geardyn::aba(c.model, data, c.q, c.dq, c.third, rotor_model).sum() +
                 geardyn::aba(c.model, data, c.q, c.dq, c.third, wrenches, rotor_model).sum();
        },
        ", foreign mounts " + std::to_string(foreign_mount_probability));
  }
}

// Every algorithm and the frame kinematics on `c`.
void expectEveryAlgorithmAllocatesNothing(const Case& c, const std::string& label) {
  geardyn::Data<double> data(c.model);
  const int nv = c.model.nv();
  geardyn::Matrix6X<double> J(6, nv), dJ(6, nv);
  const int frame = c.model.jointCount();
  expectNoAllocation([&](geardyn::RotorModel rotor_model) {
    double sum = geardyn::rnea(c.model, data, c.q, c.dq, c.third, rotor_model).sum() +
                 geardyn::aba(c.model, data, c.q, c.dq, c.third, rotor_model).sum() +
                 geardyn::massMatrix(c.model, data, c.q, rotor_model).sum() +
                 geardyn::coriolisMatrix(c.model, data, c.q, c.dq, rotor_model).sum() +
                 geardyn::forwardDynamics(c.model, data, c.q, c.dq, c.third, rotor_model).sum() +
                 geardyn::velocityTerms(c.model, data, c.q, c.dq, rotor_model).sum() +
                 geardyn::gravity(c.model, data, c.q).sum() +
                 geardyn::regressor(c.model, data, c.q, c.dq, c.third, rotor_model).sum() +
                 geardyn::kineticEnergy(c.model, data, c.q, c.dq, rotor_model) +
                 geardyn::centroidalMomentum(c.model, data, c.q, c.dq, rotor_model).sum() +
                 geardyn::centroidalMomentumMatrix(c.model, data, c.q, rotor_model).sum() +
                 geardyn::centerOfMassJacobian(c.model, data, c.q).sum();
    geardyn::forwardKinematics(c.model, data, c.q, c.dq, c.third);
    sum += geardyn::frameClassicalAcceleration(c.model, data, frame, geardyn::ReferenceFrame::LocalWorldAligned).sum();
    geardyn::frameJacobian(c.model, data, c.q, frame, geardyn::ReferenceFrame::World, J);
    geardyn::frameJacobianTimeVariation(c.model, data, c.q, c.dq, frame, geardyn::ReferenceFrame::Local, dJ);
    return sum + J.sum() + dJ.sum() + geardyn::centerOfMass(c.model, data, c.q, c.dq, c.third).sum();
  }, label);
}

// A floating base, rotors in the trunk and on any link.
TEST(Allocation, FloatingBaseAndFrameKinematicsAllocateNothing) {
  const Case c = randomCase(11, 9, true, 0.4, true);
  ASSERT_TRUE(c.model.hasFloatingBase());
  expectEveryAlgorithmAllocatesNothing(c, "");
}

// Coupling rows (differentials, belts, several rotors per joint), then mimic joints too.
TEST(Allocation, CoupledRotorsAndMimicJointsAllocateNothing) {
  const Case coupled = randomCase(12, 9, true, 0.4, true, 0.7);
  ASSERT_GT(coupled.model.rotors().size(), 9u);
  expectEveryAlgorithmAllocatesNothing(coupled, ", coupled rotors");
  const Case mimic = randomCase(13, 10, true, 0.4, true, 0.5, 0.4);
  ASSERT_TRUE(mimic.model.hasMimicJoints());
  expectEveryAlgorithmAllocatesNothing(mimic, ", mimic joints");
}

// The motor torque map, once made, on a differential with a third motor in parallel.
TEST(Allocation, MotorTorqueMapAllocatesNothing) {
  geardyn::ModelBuilder<double> builder = geardyn_test::wrist();
  builder.addRotor(geardyn_test::rowRotor({{1, 9.7}, {2, 9.7}}));
  builder.addRotor(geardyn_test::rowRotor({{1, 9.7}, {2, -9.7}}));
  builder.addRotor(geardyn_test::rowRotor({{2, 40.0}}));
  const auto model = builder.build();
  geardyn::MotorTorqueMap<double> motor_torques(model);
  const Eigen::Vector2d tau(3.0, -1.0);
  expectNoAllocation([&](geardyn::RotorModel) { return motor_torques(tau).sum(); });
}

}  // namespace
