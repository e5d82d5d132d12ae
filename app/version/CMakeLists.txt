# The version both programs print (--version): the project's, and the commit, found at
# every build by version.cmake.
set(RS_VERSION_DIR ${CMAKE_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${RS_VERSION_DIR})
add_custom_target(rs_version_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DOUT=${RS_VERSION_DIR}/rs_version_commit.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${RS_VERSION_DIR}/rs_version_commit.h
  COMMENT "the commit --version names")
add_library(rs_version INTERFACE)
target_include_directories(rs_version INTERFACE ${RS_VERSION_DIR})
target_compile_definitions(rs_version INTERFACE RS_VERSION="${PROJECT_VERSION}")
