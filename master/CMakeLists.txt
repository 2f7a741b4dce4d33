add_subdirectory(evolution)
