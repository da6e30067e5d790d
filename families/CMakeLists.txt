file(GLOB FAMILIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/expression/*.cpp)
add_library(hamilton_families STATIC ${FAMILIES_SOURCES})
add_library(hamilton::families ALIAS hamilton_families)
hamilton_room(hamilton_families families)
target_link_libraries(hamilton_families PUBLIC hamilton::algebra hamilton::common PRIVATE fmt::fmt)
