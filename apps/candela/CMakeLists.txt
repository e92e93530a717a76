# The candela command line: main.cpp and the commands here, the built-in demo
# in demo/, the explain pages and their drawing canvas in explain/.
file(GLOB_RECURSE CANDELA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(candela_cli ${CANDELA_APP_SOURCES})
set_target_properties(candela_cli PROPERTIES OUTPUT_NAME candela)
target_include_directories(candela_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(candela_cli PRIVATE candela CLI11::CLI11 candela_build_flags)
install(TARGETS candela_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
