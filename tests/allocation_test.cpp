// rnea and the other hot paths allocate nothing on the heap: every malloc in this binary
// is counted.
#include "reference/random_robot.hpp"
#include "support/from_reference.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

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

TEST(Allocation, RneaOnSevenJointsAllocatesNothing) {
  std::mt19937 rng(7);
  geardyn_test::RandomRobotOptions options;
  options.dof = 7;
  options.tree = true;
  const auto model = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
  geardyn::Data<double> data(model);
  const Eigen::VectorXd q = geardyn_test::randomVector(rng, 7, 2.0);
  const Eigen::VectorXd dq = geardyn_test::randomVector(rng, 7, 2.0);
  const Eigen::VectorXd ddq = geardyn_test::randomVector(rng, 7, 2.0);
  const geardyn::Wrenches<double> wrenches = geardyn::Wrenches<double>::Ones(6, 7);
  for (const auto rotor_model :
       {geardyn::RotorModel::Complete, geardyn::RotorModel::Approximate, geardyn::RotorModel::Rigid}) {
    const long before = allocations.load();
    double checksum = 0;
    for (int repeat = 0; repeat < 10; ++repeat) {
      checksum += geardyn::rnea(model, data, q, dq, ddq, rotor_model).sum();
      checksum += geardyn::rnea(model, data, q, dq, ddq, wrenches, rotor_model).sum();
    }
    EXPECT_EQ(allocations.load() - before, 0) << "mode " << static_cast<int>(rotor_model);
    EXPECT_TRUE(std::isfinite(checksum));
  }
}

}  // namespace

namespace {

TEST(Allocation, DynamicsOnSevenJointsAllocateNothing) {
  std::mt19937 rng(8);
  geardyn_test::RandomRobotOptions options;
  options.dof = 7;
  const auto model = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
  geardyn::Data<double> data(model);
  const Eigen::VectorXd q = geardyn_test::randomVector(rng, 7, 2.0);
  const Eigen::VectorXd dq = geardyn_test::randomVector(rng, 7, 2.0);
  const Eigen::VectorXd tau = geardyn_test::randomVector(rng, 7, 2.0);
  double checksum = 0;
  const long before = allocations.load();
  for (int repeat = 0; repeat < 10; ++repeat) {
    checksum += geardyn::massMatrix(model, data, q).sum();
    checksum += geardyn::forwardDynamics(model, data, q, dq, tau).sum();
    checksum += geardyn::nonlinearEffects(model, data, q, dq).sum();
    checksum += geardyn::gravity(model, data, q).sum();
    checksum += geardyn::kineticEnergy(model, data, q, dq) + geardyn::potentialEnergy(model, data, q);
  }
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(Allocation, CoriolisMatrixOnSevenJointsAllocatesNothing) {
  std::mt19937 rng(8);
  geardyn_test::RandomRobotOptions options;
  options.dof = 7;
  options.tree = true;
  options.foreign_mount_probability = 0.5;
  const auto model = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
  geardyn::Data<double> data(model);
  const Eigen::VectorXd q = geardyn_test::randomVector(rng, 7, 2.0);
  const Eigen::VectorXd dq = geardyn_test::randomVector(rng, 7, 2.0);
  for (const auto rotor_model :
       {geardyn::RotorModel::Complete, geardyn::RotorModel::Approximate, geardyn::RotorModel::Rigid}) {
    const long before = allocations.load();
    double checksum = 0;
    for (int repeat = 0; repeat < 10; ++repeat) {
      checksum += geardyn::coriolisMatrix(model, data, q, dq, rotor_model).sum();
    }
    EXPECT_EQ(allocations.load() - before, 0) << "mode " << static_cast<int>(rotor_model);
    EXPECT_TRUE(std::isfinite(checksum));
  }
}

TEST(Allocation, RegressorAllocatesNothing) {
  std::mt19937 rng(10);
  geardyn_test::RandomRobotOptions options;
  options.dof = 8;
  options.tree = true;
  options.foreign_mount_probability = 0.5;
  const auto model = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
  geardyn::Data<double> data(model);
  const Eigen::VectorXd q = geardyn_test::randomVector(rng, 8, 2.0);
  const Eigen::VectorXd dq = geardyn_test::randomVector(rng, 8, 2.0);
  const Eigen::VectorXd ddq = geardyn_test::randomVector(rng, 8, 2.0);
  for (const auto rotor_model :
       {geardyn::RotorModel::Complete, geardyn::RotorModel::Approximate, geardyn::RotorModel::Rigid}) {
    const long before = allocations.load();
    double checksum = 0;
    for (int repeat = 0; repeat < 10; ++repeat) {
      checksum += geardyn::regressor(model, data, q, dq, ddq, rotor_model).sum();
    }
    EXPECT_EQ(allocations.load() - before, 0) << "mode " << static_cast<int>(rotor_model);
    EXPECT_TRUE(std::isfinite(checksum));
  }
}

TEST(Allocation, AbaAllocatesNothing) {
  // Rotors on the parents (the plain articulated-body algorithm) and on any link (ports),
  // with and without external wrenches.
  for (const double foreign_mount_probability : {0.0, 0.7}) {
    std::mt19937 rng(9);
    geardyn_test::RandomRobotOptions options;
    options.dof = 9;
    options.tree = true;
    options.foreign_mount_probability = foreign_mount_probability;
    const auto model = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
    geardyn::Data<double> data(model);
    EXPECT_EQ(data.aba_workspace.port_joint.empty(), foreign_mount_probability == 0.0);
    const Eigen::VectorXd q = geardyn_test::randomVector(rng, 9, 2.0);
    const Eigen::VectorXd dq = geardyn_test::randomVector(rng, 9, 2.0);
    const Eigen::VectorXd tau = geardyn_test::randomVector(rng, 9, 2.0);
    const geardyn::Wrenches<double> wrenches = geardyn::Wrenches<double>::Ones(6, 9);
    for (const auto rotor_model :
         {geardyn::RotorModel::Complete, geardyn::RotorModel::Approximate, geardyn::RotorModel::Rigid}) {
      const long before = allocations.load();
      double checksum = 0;
      for (int repeat = 0; repeat < 10; ++repeat) {
        checksum += geardyn::aba(model, data, q, dq, tau, rotor_model).sum();
        checksum += geardyn::aba(model, data, q, dq, tau, wrenches, rotor_model).sum();
      }
      EXPECT_EQ(allocations.load() - before, 0)
          << "mode " << static_cast<int>(rotor_model) << ", foreign mounts " << foreign_mount_probability;
      EXPECT_TRUE(std::isfinite(checksum));
    }
  }
}

}  // namespace
