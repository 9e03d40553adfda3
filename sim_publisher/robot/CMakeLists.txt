# vpf_robot: the arm as data (URDF → RobotModel), its kinematics and IK, where it stands at
# the workbench, and its Bullet multibody twin. No DDS: unit-testable on its own.
add_library(vpf_robot STATIC
  robot_model.cc
  kinematics.cc
  placement.cc
  bullet_robot.cc
)
target_link_libraries(vpf_robot
  PUBLIC vpf_root_includes Eigen3::Eigen urdfdom::urdfdom_model vpf_bullet
  PRIVATE vpf_warnings vpf_data_paths)
