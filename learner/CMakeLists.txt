add_subdirectory(remps)
add_subdirectory(baselines)
