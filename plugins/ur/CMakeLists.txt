find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)  # Debian libasio-dev (standalone, header-only)
add_library(softafford_ur_impl STATIC src/rtde_protocol.cpp src/rtde_client.cpp
            src/arm_frame.cpp src/motion_limits.cpp src/arm_safety.cpp
            src/follower_program.cpp src/ur_schema.cpp src/ur_actuator.cpp)
set_target_properties(softafford_ur_impl PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(softafford_ur_impl PUBLIC SoftAfford::sdk Eigen3::Eigen Threads::Threads)
target_include_directories(softafford_ur_impl PUBLIC src SYSTEM PRIVATE "${ASIO_INCLUDE_DIR}")
target_compile_definitions(softafford_ur_impl PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)
softafford_add_plugin(ur SOURCES src/plugin.cpp LIBRARIES softafford_ur_impl)
