add_subdirectory(vsing)
