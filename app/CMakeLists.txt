add_subdirectory(glref)
add_subdirectory(cli)
