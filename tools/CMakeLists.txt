add_subdirectory(shapes)
add_subdirectory(fcg-tool)
add_subdirectory(examples)
