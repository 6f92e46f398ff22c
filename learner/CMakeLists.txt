add_subdirectory(remps)
