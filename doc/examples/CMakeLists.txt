# The examples are built with the project so they can never rot.
add_executable(random_walk_example random_walk_example.cpp)
target_link_libraries(random_walk_example PRIVATE rlinterface)
add_test(NAME random_walk_example COMMAND random_walk_example)
