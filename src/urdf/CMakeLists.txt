# geardyn::urdf: Model<double> from URDF, with gear and rotor tags. urdfdom parses the
# kinematic tree; TinyXML2 reads <transmission> and gives line numbers. Neither appears
# in the public header include/geardyn/urdf.hpp.
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)

add_library(geardyn_urdf loader.cpp diagnostics.cpp document_check.cpp transmissions.cpp srdf.cpp)
add_library(geardyn::urdf ALIAS geardyn_urdf)
set_target_properties(geardyn_urdf PROPERTIES EXPORT_NAME urdf POSITION_INDEPENDENT_CODE ON)
target_link_libraries(geardyn_urdf
  PUBLIC geardyn::geardyn
  PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(geardyn_urdf PRIVATE -Wall -Wextra -Wpedantic)
endif()

if(GEARDYN_INSTALL)
  install(TARGETS geardyn_urdf EXPORT geardyn_urdfTargets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  install(FILES "${PROJECT_SOURCE_DIR}/include/geardyn/urdf.hpp" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/geardyn")
  install(EXPORT geardyn_urdfTargets NAMESPACE geardyn:: DESTINATION "${GEARDYN_INSTALL_CMAKEDIR}")
  export(EXPORT geardyn_urdfTargets NAMESPACE geardyn:: FILE "${PROJECT_BINARY_DIR}/geardyn_urdfTargets.cmake")
endif()
