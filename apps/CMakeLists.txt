# Applications of the front end, one folder each; none includes another. robot: the box
# world behind the dialog engine's application interface (runtime/app). solitaire: a
# Klondike game model, independent of the robot's world and solver.
add_subdirectory(robot)
add_subdirectory(solitaire)
