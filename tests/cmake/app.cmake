# The application interface (runtime/app) from both sides: the box world through it
# (apps/robot), and the dialog engine driving a test-only task that is not the robot.
construe_add_test(test_app
  SOURCES test_app_robot.cpp test_app_fake.cpp
  LIBS construe_dialog construe_robot_app construe_eval construe_world)
add_dependencies(test_app grammar_en-robot)
# The solitaire application with typed requests; its replies through the task's reply
# files compiled over the robot's grammars.
construe_add_test(test_app_solitaire
  SOURCES test_app_solitaire.cpp
  LIBS construe_solitaire_app construe_reply construe_test_support)
