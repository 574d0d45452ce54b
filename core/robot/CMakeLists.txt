# robot: the arms: kinematics, meshes, collision world (FCL), motion planning (OMPL), trajectories.
# urdfdom::urdfdom_model brings console_bridge and TinyXML, which urdf_source.cpp uses directly.
nesy_floor(NAME robot
  SOURCES
    cartesian_path.cpp
    cell_motion.cpp
    collision_world.cpp
    joint_motion_planner.cpp
    mesh.cpp
    robot_model.cpp
    trajectory.cpp
    ur_kinematics.cpp
    urdf_source.cpp
  FLOORS about world
  PUBLIC Eigen3::Eigen urdfdom::urdfdom_model
  PRIVATE ${OMPL_LIBRARIES} fcl assimp::assimp fmt::fmt
)
target_include_directories(nesyplan_robot SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
