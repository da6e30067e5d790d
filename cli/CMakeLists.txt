file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hamilton ${CLI_SOURCES})
target_link_libraries(hamilton PRIVATE hamilton::server hamilton::grader hamilton::generator hamilton::algebra CLI11::CLI11 fmt::fmt)
# build/hamilton, where the README's commands expect it
hamilton_room(hamilton cli)
set_target_properties(hamilton PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
