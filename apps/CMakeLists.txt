# Applications of the front end, one folder each, independent of the robot's world and solver.
add_subdirectory(solitaire)
