# The Pinocchio side of the cross-check, a project of its own (see ../CMakeLists.txt):
# geardyn's build runs it as an ExternalProject with CMAKE_PREFIX_PATH set to the cmeel
# prefix of the `pin` wheel. It includes neither geardyn nor geardyn's urdfdom, so each
# process sees one urdfdom, one TinyXML2 and one Eigen (the one pinocchio's config finds).
cmake_minimum_required(VERSION 3.16)
project(geardyn_pinocchio_compare LANGUAGES CXX)

# CMake 3.25's FindBoost warns about every Boost newer than it knows (the wheel has 1.90).
set(Boost_NO_WARN_NEW_VERSIONS ON)
find_package(pinocchio CONFIG REQUIRED)
message(STATUS "Pinocchio ${pinocchio_VERSION} from ${pinocchio_DIR}, Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")

# Two translation units (the dynamics and the cases; the frames and centroidal
# quantities), each a couple of minutes of compiler time: instantiating Pinocchio's
# algorithms costs seconds apiece even with the wheel's precompiled instances.
add_executable(geardyn-pinocchio-compare compare.cpp kinematics.cpp)
target_compile_features(geardyn-pinocchio-compare PRIVATE cxx_std_17)
# geardyn_pinocchio/extended_tree.hpp, shared with geardyn-bench.
target_include_directories(geardyn-pinocchio-compare PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../../../interop")
# parsers (urdf::buildModel) and default (rnea), both precompiled in the wheel.
target_link_libraries(geardyn-pinocchio-compare PRIVATE pinocchio::pinocchio_parsers pinocchio::pinocchio_default)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # Pinocchio's own headers are not warning-clean under -Wpedantic; they come in as
  # system headers (imported targets), ours get the usual warnings.
  target_compile_options(geardyn-pinocchio-compare PRIVATE -Wall -Wextra)
endif()
# NDEBUG in every configuration, as the wheel's libraries are built: the Pinocchio code
# instantiated here (crba, aba, frames, centroidal) would otherwise keep its internal
# debug assertions, which abort on ill-scaled models of the corpus (a 6x6 articulated
# inertia symmetric only to 1.5e-8 absolute, a joint transform checked to 1e-12). The
# comparator itself asserts nothing: every result is compared with geardyn's instead.
target_compile_definitions(geardyn-pinocchio-compare PRIVATE NDEBUG)
