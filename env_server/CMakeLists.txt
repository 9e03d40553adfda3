# The lock-step env protocol, served once over DDS (env_server.h); the Bullet world
# (sim_publisher/) and the robot over RSI (robot_gateway/) are its backends.
add_library(vpf_env_server STATIC env_server.cc)
target_link_libraries(vpf_env_server PUBLIC vpf_pipeline vpf_task PRIVATE vpf_warnings)
