# construe_robot_app: the box world as an application of the dialog engine
# (construe/app/application.hpp): the solver and the simulated world behind the interface,
# the recording world and the room's picture, and the world's views in the reply file's words.
add_library(construe_robot_app STATIC
  src/recorder.cpp
  src/robot_app.cpp
  src/scene_svg.cpp
  src/world_views.cpp)
target_include_directories(construe_robot_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(construe_robot_app
  PUBLIC construe_app construe_solver construe_world construe_reply
  PRIVATE construe_dialog construe_text construe_warnings)
