# Cross-check against Pinocchio, when the `pin` wheel is installed
# (`python3 -m pip install pin==4.1.0 example-robot-data==6.0.0`, as .ci/run does).
#
# Every test compares geardyn with Pinocchio on random states (geardyn's
# randomConfiguration within the joint limits, a static state among them), joints matched
# by name (geardyn numbers a link's children in document order, Pinocchio by name; a
# continuous joint is one angle in geardyn, (cos q, sin q) in Pinocchio; a free-flyer's
# [x y z qx qy qz qw] and [v; w] are the same in both), each quantity to 1e-9 relative to
# max(|Pinocchio's|inf, 1), with every rotor model:
#   rotors removed          = Pinocchio on the URDF as parsed;
#   Rigid                   = Pinocchio with each rotor's rigid body added to its mount's inertia;
#   Approximate             = the same with armature k_r^2 I_m (with coupling rows the
#                             diagonal of G^T diag(I_m) G, and the rest of it added by hand);
#   Complete                = Pinocchio on the extended tree
#                             (interop/geardyn_pinocchio/extended_tree.hpp: each
#                             rotor a body of its own on a revolute joint about its spin axis
#                             at its centre, at theta_r = k_r q_j, or sum_j gamma_rj q_j for a
#                             coupling row; an already counted rotor
#                             body, rigid_body_in_mount_inertial, spins as I_m z z^T alone and
#                             its mount gives that back), reduced by P (v_ext = P v):
#                             tau = P^T tau_ext, M = P^T M_ext P, h = P^T h_ext, ddq = M^-1 (tau - h).
# --full compares rnea, nonlinearEffects (pinocchio::nonLinearEffects), massMatrix
# (pinocchio::crba, symmetrised, whole), gravity (pinocchio::computeGeneralizedGravity) and
# aba (pinocchio::aba with the same random tau;
# held to 1e-9 where cond(M) <= 1e6, reported otherwise, its backward error always;
# skipped where M is singular: massless links without armature); without it, rnea alone.
# --frames N adds, for N states, on the model without rotors, every geardyn frame against
# Pinocchio's frame of the same name: placement, velocity, acceleration, classical
# acceleration, Jacobian and its time variation in LOCAL, WORLD and LOCAL_WORLD_ALIGNED;
# centerOfMass (with velocity and acceleration), its Jacobian, centroidalMomentum and its
# matrix; and the complete model's centroidal momentum, matrix and centre of mass against
# the extended tree's (without the rotors on link 0, which geardyn leaves out).
#
# pinocchio_corpus: every URDF that example-robot-data ships (globbed here, at configure
# time) that pinocchio::urdf::buildModel loads, geardyn must load as it is and match, with
# --full --frames 2 (mimic joints independent in both, Pinocchio's default); a file that
# Pinocchio refuses is listed, not compared. Where the package's SRDF has <rotor_params>,
# geardyn loads it too (LoadOptions::srdf) and its approximate model must equal Pinocchio
# after pinocchio::srdf::loadRotorParameters. The SRDF of a URDF is the one of the same
# stem in the package's srdf/ directory, else the package's only SRDF: example-robot-data's
# loaders pair talos.srdf with the talos_data URDFs (this rule adds
# talos_reduced_corrected.urdf) and simple_humanoid.srdf with simple_humanoid.urdf, the
# only pairs whose SRDF has <rotor_params>. (The 6.0.0 wheel has no Python loaders to ask.)
#
# pinocchio_corpus_mimic: the same files with mimic joints followed in both: geardyn's
# default (LoadOptions::MimicJoints::Follow; the dump's --mimic) against
# pinocchio::urdf::buildModel(path, model, false, mimic = true) (the compare's --mimic). A
# JointModelMimic has no coordinate of its own (its idx_q, idx_v are its source's, nq = nv
# = 0), and Pinocchio 4.1's rnea, nonLinearEffects, computeGeneralizedGravity, crba, frame
# placements, velocities, accelerations and Jacobians, centre of mass and its Jacobian and
# centroidal map give, as geardyn, the independent coordinates' quantities by virtual work
# (tau = P^T tau_tree, M = P^T M_tree P, J = J_tree P): all are compared. What its mimic
# joints do not support is computed on its model of the same file with every joint
# independent (mimic = false, the "tree"), reduced by P from each JointModelMimic's scaling
# (and q_tree from its offset): the extended tree of the complete model, aba (pinocchio::aba
# refuses mimic joints; M^-1 (tau - h) instead) and frameJacobianTimeVariation (its mimic
# model's differs from dJ_tree P in LOCAL: reported, not held to the tolerance). On a model
# with mimic joints geardyn's aba and forwardDynamics are both compared (were aba to refuse
# one, the dump says so once and only forwardDynamics is). The mimic relations (source,
# multiplier, offset) must be the same in both. Pinocchio refuses three files more than
# without mimic joints (romeo.urdf, talos_full_v2.urdf, talos_full_v2_box.urdf): it adds
# joints depth first, a link's children by name, and needs a mimicked joint before its
# mimic, which these files do not have (the listing names the joints); and
# alex_psyonic_hands.urdf, whose <mimic> elements name joints that do not exist, both
# refuse in either mode. Files without mimic joints give the same results in both modes.
#
# pinocchio_mimic.<name>: URDFs with mimic joints, followed in both, one test each, the
# number of mimic joints required (--expect-mimic): example-robot-data's Panda with its
# fingers (1) and Baxter (2) with --full --frames 3; the Panda with random rotors and
# coupling rows (--synthetic-rotors --coupled-rotors: rotors on the mimic finger too, rows
# with an entry on it, which both re-express on its source times the multiplier); the PR2
# (10 mimic joints) on a free-flyer with random rotors; and the bundled Panda with its
# fingers (examples/models/panda_fingers.urdf) with its own rotors.
#
# pinocchio_corpus_floating: the same files with a free-flyer root in both
# (LoadOptions::floating_base; buildModel(path, JointModelFreeFlyer(), model)) and random
# rotors on every joint (geardyn-pinocchio-dump --synthetic-rotors: on the parent at the
# joint's origin along its axis, on any ancestor with a random centre and axis, or already
# in the parent's inertial), 10 states, --full --frames 2; the SRDFs are not read.
#
# pinocchio_floating.<robot>: legged robots and humanoids of example-robot-data one test
# each, free-flyer and random rotors as above (some on the trunk, required), 25 states,
# --full --frames 3; and the bundled Mini Cheetah on a free-flyer with its own rotors (the
# ab/ad rotors on the trunk; its four unrealisable thigh inertias: geardyn warns, 4 times,
# Pinocchio loads them as they are).
#
# pinocchio_crosscheck.<model>: the bundled URDFs (examples/models/*.urdf, fixed bases),
# the test trees of models/ (tree.urdf; floating_tree.urdf, whose own `floating` joint
# from a bodiless world is the free-flyer in both, with rotors on the trunk) and Drake's
# iiwa 14 and Panda (tests/models/drake), --full --frames 3; the complete model must
# differ from the approximate one on puma560, elbow, the trees and the Mini Cheetah, or
# the rotor checks prove nothing.
#
# pinocchio_coupled.<model>: coupling rows (docs/transmissions.md, "The independent exact
# check"): geardyn-pinocchio-dump --coupled-rotors adds, with ModelBuilder::addRotor and
# beside the model's own (or random) rotors, a differential (two rotors with rows
# {i: a, j: b}, {i: c, j: d} on the deepest joint j whose parent joint i moves, mounted on
# i's parent: the Panda's joints 6 and 7 from link 5), a belt (a one-entry row on a link
# two or more levels above its joint), one on the base (link 0; with a free-flyer the
# trunk, and one more on the world) and a second rotor on a joint that has one. The
# extended tree then has one revolute body per rotor, turned by its row, P its rows at the
# rotors' velocities: rnea, nonlinearEffects and massMatrix to 1e-9 (τ = Pᵀ τ_ext,
# M = Pᵀ M_ext P) and aba against M⁻¹ (τ − h); the approximate model against Pinocchio's
# armature (Γᵀ diag(I_m) Γ's diagonal) plus the rest of Γᵀ diag(I_m) Γ by hand (aba then
# against M⁻¹ (τ − h) too). Fixed bases (the Drake Panda and iiwa, tree.urdf) and
# floating ones (floating_tree.urdf, the Mini Cheetah, and with example-robot-data Solo 12
# and ANYmal C with random rotors), 15 states, --full --frames 2 (the complete model's
# centroidal momentum against the extended tree's).
#
# Two processes, two builds. The pin wheel ships urdfdom 6, TinyXML2 11 and
# console_bridge of its own, while geardyn::urdf links Debian's urdfdom 3 and TinyXML2 9:
#   - in one CMake project, find_package(pinocchio) would reuse the cached Debian
#     urdfdom_DIR and fail at generate time (urdfdom::urdf_parser missing), so Pinocchio
#     is configured in a project of its own, compare/, built as an ExternalProject;
#   - in one process, the two urdfdom and TinyXML2 libraries would export the same
#     symbols, so the geardyn side, geardyn-pinocchio-dump (built here, linking
#     geardyn::urdf), runs as a child process of geardyn-pinocchio-compare and prints
#     its model and results as text (the format: dump.cpp's header).
# Each translation unit thus sees one Eigen: dump.cpp geardyn's, compare/'s the one
# pinocchio's config finds (Debian's when the wheel brings none). compare/ instantiates
# much of Pinocchio (about 4 minutes of compiler time, in two translation units built
# GEARDYN_PINOCCHIO_COMPARE_JOBS at a time); the tests take about 10 s on two cores.
#
# Without the wheel the cross-check reports itself as skipped, unless it is required:
# GEARDYN_REQUIRE_PINOCCHIO=ON, or the environment variable GEARDYN_REQUIRE_PINOCCHIO=1
# at configure time (.ci/run sets it: ./run passes no CMake arguments), makes configure
# fail when Pinocchio or example-robot-data is not found. A tree that turns the
# cross-check off (GEARDYN_PINOCCHIO_CROSSCHECK=OFF, as ./run sanitize and tsan do) is
# not affected.

option(GEARDYN_PINOCCHIO_CROSSCHECK "Cross-check geardyn against Pinocchio when the pin wheel is found" ON)
option(GEARDYN_REQUIRE_PINOCCHIO
  "Fail at configure time when Pinocchio or example-robot-data is not found (also: environment GEARDYN_REQUIRE_PINOCCHIO=1)" OFF)
set(GEARDYN_PINOCCHIO_PREFIX "" CACHE PATH
  "The pin wheel's cmeel prefix (.../site-packages/cmeel.prefix); empty: ask python3")
# The versions .ci/run installs; others work, with a note.
set(pinned_pinocchio_version 4.1.0)
set(pinned_robot_data_version 6.0.0)
set(pinned_packages "pin==${pinned_pinocchio_version} example-robot-data==${pinned_robot_data_version}")

set(require_pinocchio OFF)
if(GEARDYN_REQUIRE_PINOCCHIO OR "$ENV{GEARDYN_REQUIRE_PINOCCHIO}")
  set(require_pinocchio ON)
endif()

set(pinocchio_prefix "${GEARDYN_PINOCCHIO_PREFIX}")
set(robots_dir "")
set(skip_reason "")

if(NOT GEARDYN_PINOCCHIO_CROSSCHECK)
  set(skip_reason "disabled (GEARDYN_PINOCCHIO_CROSSCHECK is OFF)")
elseif(NOT TARGET geardyn::urdf)
  set(skip_reason "the geardyn::urdf component is not part of this build")
else()
  # Ask python3 where the cmeel prefixes are: every sys.path entry may hold one
  # (site-packages/cmeel.prefix), as cmeel itself looks them up.
  find_program(GEARDYN_PYTHON3 NAMES python3 DOC "python3, to find the pin wheel's cmeel prefix")
  if(GEARDYN_PYTHON3)
    execute_process(
      COMMAND "${GEARDYN_PYTHON3}" -c [[
import os, sys
pinocchio, robots, sites = "", "", []
for entry in sys.path:
    if not entry or not os.path.isdir(entry):
        continue
    if os.path.basename(entry) in ("site-packages", "dist-packages"):
        sites.append(entry)
    prefix = os.path.join(entry, "cmeel.prefix")
    if not pinocchio and os.path.isfile(os.path.join(prefix, "lib", "cmake", "pinocchio", "pinocchioConfig.cmake")):
        pinocchio = prefix
    if not robots and os.path.isdir(os.path.join(prefix, "share", "example-robot-data", "robots")):
        robots = os.path.join(prefix, "share", "example-robot-data", "robots")
print(pinocchio.replace(os.sep, "/"))
print(robots.replace(os.sep, "/"))
print("|".join(s.replace(os.sep, "/") for s in sites))
]]
      OUTPUT_VARIABLE python_answer
      RESULT_VARIABLE python_result
      ERROR_QUIET)
    if(python_result EQUAL 0)
      string(REPLACE "\n" ";" python_answer "${python_answer}")
      list(LENGTH python_answer answer_length)
      if(answer_length GREATER_EQUAL 3)
        list(GET python_answer 0 python_pinocchio)
        list(GET python_answer 1 robots_dir)
        list(GET python_answer 2 python_sites)
        string(REPLACE "|" ";" python_sites "${python_sites}")
        if(NOT pinocchio_prefix)
          set(pinocchio_prefix "${python_pinocchio}")
        endif()
        # Re-run this detection (CMake re-configures) when a package is installed into
        # or removed from python's site directories.
        foreach(site IN LISTS python_sites)
          if(IS_DIRECTORY "${site}")
            set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${site}")
          endif()
        endforeach()
      endif()
    endif()
  endif()
  if(NOT robots_dir AND pinocchio_prefix AND IS_DIRECTORY "${pinocchio_prefix}/share/example-robot-data/robots")
    set(robots_dir "${pinocchio_prefix}/share/example-robot-data/robots")
  endif()
  set(pinocchio_config_dir "${pinocchio_prefix}/lib/cmake/pinocchio")
  if(NOT pinocchio_prefix OR NOT EXISTS "${pinocchio_config_dir}/pinocchioConfig.cmake")
    if(NOT GEARDYN_PYTHON3)
      set(skip_reason "Pinocchio not found (no python3 to ask for the pin wheel)")
    else()
      set(skip_reason "Pinocchio not found")
    endif()
  endif()
endif()

if(require_pinocchio AND GEARDYN_PINOCCHIO_CROSSCHECK)
  if(skip_reason)
    message(FATAL_ERROR "The Pinocchio cross-check is required (GEARDYN_REQUIRE_PINOCCHIO) but cannot run: "
      "${skip_reason}. Install the wheels into the python3 found first on PATH "
      "(python3 -m pip install ${pinned_packages}) or set GEARDYN_PINOCCHIO_PREFIX.")
  elseif(NOT robots_dir)
    message(FATAL_ERROR "The Pinocchio cross-check is required (GEARDYN_REQUIRE_PINOCCHIO) but example-robot-data "
      "was not found beside Pinocchio in ${pinocchio_prefix} (python3 -m pip install ${pinned_packages}).")
  endif()
endif()

if(skip_reason)
  if(skip_reason MATCHES "^Pinocchio not found")
    message(STATUS "${skip_reason}: the Pinocchio cross-check is skipped (python3 -m pip install ${pinned_packages} to enable it)")
  else()
    message(STATUS "Pinocchio cross-check skipped: ${skip_reason}")
  endif()
  # Shown by ctest as "***Skipped", and listed under "The following tests did not run".
  add_test(NAME pinocchio_crosscheck_skipped
    COMMAND "${CMAKE_COMMAND}" -E echo
      "Pinocchio cross-check skipped: ${skip_reason} (python3 -m pip install ${pinned_packages} to enable it)")
  set_tests_properties(pinocchio_crosscheck_skipped PROPERTIES
    SKIP_REGULAR_EXPRESSION "cross-check skipped" LABELS pinocchio)
  return()
endif()

set(pinocchio_version "")
if(EXISTS "${pinocchio_config_dir}/pinocchioConfigVersion.cmake")
  file(STRINGS "${pinocchio_config_dir}/pinocchioConfigVersion.cmake" version_line
    REGEX "^set\\(PACKAGE_VERSION \"[0-9.]+\"\\)" LIMIT_COUNT 1)
  string(REGEX REPLACE "^[^\"]*\"([0-9.]+)\".*" "\\1" pinocchio_version "${version_line}")
endif()
message(STATUS "Pinocchio ${pinocchio_version} found in ${pinocchio_prefix}: the Pinocchio cross-check is on")
if(NOT pinocchio_version VERSION_EQUAL pinned_pinocchio_version)
  message(STATUS "Pinocchio cross-check: Pinocchio ${pinocchio_version}, not ${pinned_pinocchio_version} as .ci/run installs")
endif()

# ---- The geardyn side: geardyn::urdf, no Pinocchio ------------------------------

add_executable(geardyn-pinocchio-dump dump.cpp)
target_link_libraries(geardyn-pinocchio-dump PRIVATE geardyn::urdf geardyn::geardyn)
geardyn_test_compile_options(geardyn-pinocchio-dump)

# ---- The Pinocchio side: its own CMake project -----------------------------------

include(ExternalProject)
set(compare_dir "${CMAKE_CURRENT_BINARY_DIR}/compare")
set(compare_exe "${compare_dir}/geardyn-pinocchio-compare${CMAKE_EXECUTABLE_SUFFIX}")
get_property(multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(multi_config)
  set(compare_build_type "$<CONFIG>")
  set(compare_exe "${compare_dir}/$<CONFIG>/geardyn-pinocchio-compare${CMAKE_EXECUTABLE_SUFFIX}")
else()
  set(compare_build_type "${CMAKE_BUILD_TYPE}")
endif()
# Its two translation units build in parallel, at most GEARDYN_PINOCCHIO_COMPARE_JOBS at
# a time (the inner build tool does not share the outer one's job limit).
set(GEARDYN_PINOCCHIO_COMPARE_JOBS 2 CACHE STRING
  "Parallel compile jobs of the Pinocchio side of the cross-check (its own build, run by this one)")
set(compare_config "")
if(multi_config)
  set(compare_config --config "$<CONFIG>")
endif()
# The same per-configuration flags as this build (./run's -O2 -g1, not CMake's default -g,
# which made its larger unit take half as long again to compile).
set(compare_config_flags "")
foreach(config DEBUG RELEASE RELWITHDEBINFO MINSIZEREL)
  list(APPEND compare_config_flags "-DCMAKE_CXX_FLAGS_${config}=${CMAKE_CXX_FLAGS_${config}}")
endforeach()
ExternalProject_Add(geardyn-pinocchio-compare
  SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/compare"
  BINARY_DIR "${compare_dir}"
  PREFIX "${CMAKE_CURRENT_BINARY_DIR}/compare-external"
  CMAKE_ARGS
    "-DCMAKE_BUILD_TYPE=${compare_build_type}"
    "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
    ${compare_config_flags}
    "-DCMAKE_PREFIX_PATH=${pinocchio_prefix}"
  BUILD_COMMAND "${CMAKE_COMMAND}" --build <BINARY_DIR> ${compare_config} --parallel ${GEARDYN_PINOCCHIO_COMPARE_JOBS}
  BUILD_ALWAYS ON          # its own build tool decides what is out of date
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS "${compare_exe}")

# ---- The example-robot-data corpus --------------------------------------------

if(robots_dir)
  set(robot_data_version "")
  if(EXISTS "${robots_dir}/../package.xml")
    file(STRINGS "${robots_dir}/../package.xml" version_line REGEX "<version>" LIMIT_COUNT 1)
    string(REGEX REPLACE ".*<version>([^<]*)</version>.*" "\\1" robot_data_version "${version_line}")
  endif()
  if(NOT robot_data_version VERSION_EQUAL pinned_robot_data_version)
    message(STATUS "Pinocchio cross-check: example-robot-data ${robot_data_version}, not "
      "${pinned_robot_data_version} as .ci/run installs")
  endif()

  # One line a file: the URDF, and a tab and its SRDF when that has <rotor_params>.
  file(GLOB_RECURSE corpus_urdfs CONFIGURE_DEPENDS "${robots_dir}/*.urdf")
  list(SORT corpus_urdfs)
  set(corpus_text "")
  set(corpus_pairs "")
  foreach(urdf IN LISTS corpus_urdfs)
    file(RELATIVE_PATH relative "${robots_dir}" "${urdf}")
    string(REGEX REPLACE "/.*" "" package "${relative}")
    get_filename_component(stem "${urdf}" NAME_WLE)
    file(GLOB package_srdfs "${robots_dir}/${package}/srdf/*.srdf")
    list(LENGTH package_srdfs srdf_count)
    set(srdf "")
    if(EXISTS "${robots_dir}/${package}/srdf/${stem}.srdf")
      set(srdf "${robots_dir}/${package}/srdf/${stem}.srdf")
    elseif(srdf_count EQUAL 1)
      list(GET package_srdfs 0 srdf)
    endif()
    if(srdf)
      file(READ "${srdf}" srdf_text)
      string(FIND "${srdf_text}" "<rotor_params" at)
      if(at EQUAL -1)
        set(srdf "")
      endif()
    endif()
    if(srdf)
      string(APPEND corpus_text "${urdf}\t${srdf}\n")
      file(RELATIVE_PATH srdf_relative "${robots_dir}" "${srdf}")
      list(APPEND corpus_pairs "${relative} + ${srdf_relative}")
    else()
      string(APPEND corpus_text "${urdf}\n")
    endif()
  endforeach()
  list(LENGTH corpus_urdfs corpus_count)
  list(LENGTH corpus_pairs pair_count)
  message(STATUS "Pinocchio cross-check: example-robot-data ${robot_data_version}, ${corpus_count} URDF files, "
    "${pair_count} with SRDF rotor parameters")
  foreach(pair IN LISTS corpus_pairs)
    message(STATUS "  ${pair}")
  endforeach()
  set(corpus_list "${CMAKE_CURRENT_BINARY_DIR}/example_robot_data_corpus.txt")
  set(old "")
  if(EXISTS "${corpus_list}")
    file(READ "${corpus_list}" old)
  endif()
  if(NOT old STREQUAL corpus_text)  # rewrite only a changed list
    file(WRITE "${corpus_list}" "${corpus_text}")
  endif()
  add_test(NAME pinocchio_corpus
    COMMAND "${compare_exe}" --dump "$<TARGET_FILE:geardyn-pinocchio-dump>" --corpus "${corpus_list}"
      --root "${robots_dir}" --label "example-robot-data ${robot_data_version}" --full --frames 2)
  set_tests_properties(pinocchio_corpus PROPERTIES TIMEOUT 300 LABELS pinocchio)
  # The same files, each with a free-flyer root and random rotors on every joint (the
  # SRDFs are not read: their rotors would be replaced).
  add_test(NAME pinocchio_corpus_floating
    COMMAND "${compare_exe}" --dump "$<TARGET_FILE:geardyn-pinocchio-dump>" --corpus "${corpus_list}"
      --root "${robots_dir}" --label "example-robot-data ${robot_data_version}" --floating-base --synthetic-rotors
      --full --frames 2 --samples 10)
  set_tests_properties(pinocchio_corpus_floating PROPERTIES TIMEOUT 300 LABELS pinocchio)
  # The same files with mimic joints followed in both: geardyn's default
  # (LoadOptions::MimicJoints::Follow), Pinocchio's buildModel with mimic = true.
  add_test(NAME pinocchio_corpus_mimic
    COMMAND "${compare_exe}" --dump "$<TARGET_FILE:geardyn-pinocchio-dump>" --corpus "${corpus_list}"
      --root "${robots_dir}" --label "example-robot-data ${robot_data_version}" --mimic --full --frames 2)
  set_tests_properties(pinocchio_corpus_mimic PROPERTIES TIMEOUT 300 LABELS pinocchio)

  # URDFs with mimic joints one test each, followed in both (see the header):
  # name|file under robots/|mimic joints|options.
  set(mimic_robots
    "panda|panda_description/urdf/panda.urdf|1|--frames 3"
    "baxter|baxter_description/urdf/baxter.urdf|2|--frames 3"
    "panda_rotors|panda_description/urdf/panda.urdf|1|--synthetic-rotors --coupled-rotors --frames 2 --samples 15 --expect-coupling --expect-transmissions"
    "pr2_floating|pr2_description/urdf/pr2.urdf|10|--floating-base --synthetic-rotors --frames 2 --samples 10 --expect-coupling --expect-trunk-rotors")
  foreach(entry IN LISTS mimic_robots)
    string(REPLACE "|" ";" entry "${entry}")
    list(GET entry 0 name)
    list(GET entry 1 file)
    list(GET entry 2 mimic_count)
    list(GET entry 3 options)
    separate_arguments(options)
    add_test(NAME pinocchio_mimic.${name}
      COMMAND "${compare_exe}" --dump "$<TARGET_FILE:geardyn-pinocchio-dump>" --urdf "${robots_dir}/${file}"
        --mimic --full --expect-mimic ${mimic_count} ${options})
    set_tests_properties(pinocchio_mimic.${name} PROPERTIES TIMEOUT 120 LABELS pinocchio)
  endforeach()

  # Floating-base robots one test each: a free-flyer root (Pinocchio:
  # buildModel(path, JointModelFreeFlyer(), model)), random rotors on every joint (some on
  # the trunk), every check. name|file under robots/.
  set(floating_robots
    "solo12|solo_description/robots/solo12.urdf"
    "anymal_b|anymal_b_simple_description/robots/anymal.urdf"
    "anymal_c|anymal_c_simple_description/urdf/anymal.urdf"
    "a1|a1_description/urdf/a1.urdf"
    "go1|go1_description/urdf/go1.urdf"
    "go2|go2_description/urdf/go2.urdf"
    "hyq|hyq_description/robots/hyq_no_sensors.urdf"
    "g1|g1_description/urdf/g1_29dof_rev_1_0.urdf"
    "talos_reduced|talos_data/robots/talos_reduced.urdf"
    "romeo|romeo_description/urdf/romeo.urdf")
  # Coupling rows on legged robots with random rotors (see pinocchio_coupled below).
  foreach(entry IN ITEMS "solo12|solo_description/robots/solo12.urdf" "anymal_c|anymal_c_simple_description/urdf/anymal.urdf")
    string(REPLACE "|" ";" entry "${entry}")
    list(GET entry 0 name)
    list(GET entry 1 file)
    add_test(NAME pinocchio_coupled.${name}
      COMMAND "${compare_exe}" --dump "$<TARGET_FILE:geardyn-pinocchio-dump>" --urdf "${robots_dir}/${file}"
        --floating-base --synthetic-rotors --coupled-rotors --full --frames 2 --samples 15
        --expect-coupling --expect-trunk-rotors --expect-transmissions)
    set_tests_properties(pinocchio_coupled.${name} PROPERTIES TIMEOUT 120 LABELS pinocchio)
  endforeach()
  foreach(entry IN LISTS floating_robots)
    string(REPLACE "|" ";" entry "${entry}")
    list(GET entry 0 name)
    list(GET entry 1 file)
    # A file missing from another example-robot-data version fails the test, by name.
    add_test(NAME pinocchio_floating.${name}
      COMMAND "${compare_exe}" --dump "$<TARGET_FILE:geardyn-pinocchio-dump>" --urdf "${robots_dir}/${file}"
        --floating-base --synthetic-rotors --full --frames 3 --expect-coupling --expect-trunk-rotors)
    set_tests_properties(pinocchio_floating.${name} PROPERTIES TIMEOUT 120 LABELS pinocchio)
  endforeach()
else()
  message(STATUS "Pinocchio cross-check: example-robot-data not found, only the bundled models "
    "(python3 -m pip install ${pinned_packages})")
  add_test(NAME pinocchio_corpus_skipped
    COMMAND "${CMAKE_COMMAND}" -E echo
      "Pinocchio cross-check of example-robot-data skipped: example-robot-data not found (python3 -m pip install ${pinned_packages})")
  set_tests_properties(pinocchio_corpus_skipped PROPERTIES
    SKIP_REGULAR_EXPRESSION "skipped" LABELS pinocchio)
endif()

# ---- The models -------------------------------------------------------------------

file(GLOB bundled_urdfs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/models/*.urdf")
# models/tree.urdf: a test-only tree with what the bundled chains lack (see its header).
file(GLOB test_urdfs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/models/*.urdf")
# Drake's iiwa 14 and Panda, with drake:gear_ratio and drake:rotor_inertia on every joint
# (tests/models/drake/README.md).
file(GLOB drake_urdfs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/models/drake/*.urdf")
set(models ${bundled_urdfs} ${test_urdfs} ${drake_urdfs})

foreach(urdf IN LISTS models)
  get_filename_component(stem "${urdf}" NAME_WE)
  set(extra "")
  if(stem MATCHES "^(puma560|elbow|tree)$")
    # Rotors whose spin couples with their carrier's rotation: the complete model must
    # differ from Pinocchio's armature model, or the comparison proves nothing.
    set(extra --expect-coupling)
  elseif(stem MATCHES "^(iiwa14_no_collision|panda_arm)$")
    # Every joint has its rotor: the approximate comparison is not vacuous.
    set(extra --expect-armature 7)
  elseif(stem STREQUAL "floating_tree")
    # Its own floating joint: a free-flyer in both without a root joint added.
    set(extra --expect-coupling --expect-trunk-rotors --expect-armature 5 --expect-warnings 0)
  elseif(stem STREQUAL "mini_cheetah")
    # Fixed here (the trunk is link 0); pinocchio_floating.mini_cheetah floats it.
    set(extra --expect-coupling --expect-armature 12 --expect-warnings 4)
  elseif(stem STREQUAL "panda_fingers")
    # Its mimic finger loads as an independent joint here, with a warning;
    # pinocchio_mimic.panda_fingers follows it.
    set(extra --expect-coupling --expect-armature 7 --expect-warnings 1)
  endif()
  add_test(NAME pinocchio_crosscheck.${stem}
    COMMAND "${compare_exe}" --dump "$<TARGET_FILE:geardyn-pinocchio-dump>" --urdf "${urdf}" --full --frames 3 ${extra})
  set_tests_properties(pinocchio_crosscheck.${stem} PROPERTIES TIMEOUT 120 LABELS pinocchio)
endforeach()

# The bundled Panda with its fingers, the mimic finger followed in both (see the header).
add_test(NAME pinocchio_mimic.panda_fingers
  COMMAND "${compare_exe}" --dump "$<TARGET_FILE:geardyn-pinocchio-dump>"
    --urdf "${PROJECT_SOURCE_DIR}/examples/models/panda_fingers.urdf" --mimic --full --frames 3
    --expect-mimic 1 --expect-coupling --expect-armature 7 --expect-warnings 0)
set_tests_properties(pinocchio_mimic.panda_fingers PROPERTIES TIMEOUT 120 LABELS pinocchio)

# The bundled Mini Cheetah on a free-flyer, with its own rotors (the ab/ad rotors on the
# trunk, the other ones on moving links; its four thigh inertias are not realisable:
# geardyn loads them with a warning each, Pinocchio as they are).
add_test(NAME pinocchio_floating.mini_cheetah
  COMMAND "${compare_exe}" --dump "$<TARGET_FILE:geardyn-pinocchio-dump>"
    --urdf "${PROJECT_SOURCE_DIR}/examples/models/mini_cheetah.urdf" --floating-base --full --frames 3
    --expect-coupling --expect-trunk-rotors --expect-armature 12 --expect-warnings 4)
set_tests_properties(pinocchio_floating.mini_cheetah PROPERTIES TIMEOUT 120 LABELS pinocchio)

# Coupling rows (see the header): a differential, belts, one on the base and a second
# rotor on a joint, added beside each model's own rotors.
function(add_coupled_test name urdf)
  add_test(NAME pinocchio_coupled.${name}
    COMMAND "${compare_exe}" --dump "$<TARGET_FILE:geardyn-pinocchio-dump>" --urdf "${urdf}" --coupled-rotors
      --full --frames 2 --samples 15 --expect-coupling --expect-transmissions ${ARGN})
  set_tests_properties(pinocchio_coupled.${name} PROPERTIES TIMEOUT 120 LABELS pinocchio)
endfunction()
add_coupled_test(panda_arm "${PROJECT_SOURCE_DIR}/tests/models/drake/panda_arm.urdf")
add_coupled_test(iiwa14 "${PROJECT_SOURCE_DIR}/tests/models/drake/iiwa14_no_collision.urdf")
add_coupled_test(tree "${CMAKE_CURRENT_SOURCE_DIR}/models/tree.urdf")
add_coupled_test(floating_tree "${CMAKE_CURRENT_SOURCE_DIR}/models/floating_tree.urdf" --expect-trunk-rotors)
add_coupled_test(mini_cheetah "${PROJECT_SOURCE_DIR}/examples/models/mini_cheetah.urdf" --floating-base
  --expect-trunk-rotors)
