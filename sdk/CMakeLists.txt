# The SDK: public headers plus libsoftafford_sdk.so (parameter schemas and values, meshes,
# node sets, markers, Jacobian checks) that the core and every plugin link.
file(GLOB SOFTAFFORD_SDK_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(softafford_sdk SHARED ${SOFTAFFORD_SDK_SOURCES})
add_library(SoftAfford::sdk ALIAS softafford_sdk)
target_include_directories(softafford_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(softafford_sdk PUBLIC Eigen3::Eigen Threads::Threads)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(softafford_sdk PRIVATE OpenMP::OpenMP_CXX)  # serial_linear_algebra.cpp
set_target_properties(softafford_sdk PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME sdk)
install(TARGETS softafford_sdk EXPORT SoftAffordTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/softafford DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
