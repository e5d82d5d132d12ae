add_subdirectory(version)
add_subdirectory(glref)
add_subdirectory(cli)
add_subdirectory(gui)
