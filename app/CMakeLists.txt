add_subdirectory(glref)
add_subdirectory(cli)
add_subdirectory(gui)
