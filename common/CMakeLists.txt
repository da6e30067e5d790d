file(GLOB COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hamilton_common STATIC ${COMMON_SOURCES})
add_library(hamilton::common ALIAS hamilton_common)
target_include_directories(hamilton_common PUBLIC ${PROJECT_SOURCE_DIR})
