add_subdirectory(remps)
add_subdirectory(baselines)
add_subdirectory(runner)
