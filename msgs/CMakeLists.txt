cmake_minimum_required(VERSION 3.8)
project(cricket_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/MotorStates.msg"
  "msg/EnergyState.msg"
  "msg/NegotiationEvent.msg"
  "msg/LocomotionMode.msg"
  "msg/GaitStatus.msg"
  "msg/GaitCommand.msg"
  "msg/StepDescription.msg"
  DEPENDENCIES builtin_interfaces std_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
