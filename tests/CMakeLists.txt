include(GoogleTest)
add_subdirectory(evolution)
