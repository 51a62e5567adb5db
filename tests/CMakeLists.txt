add_subdirectory(reference)
add_subdirectory(components)
add_subdirectory(framework)
add_subdirectory(plugins)
