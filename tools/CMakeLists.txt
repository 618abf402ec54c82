# Developer tools that are not part of the product: the documentation screenshots.
add_executable(deltalab_screenshots screenshots.cpp)
target_link_libraries(deltalab_screenshots PRIVATE deltalab::app deltalab::warnings)

# Regenerates the tables of docs/register-map.md from the register table (core only).
add_executable(deltalab_register_doc register_map_doc.cpp)
target_link_libraries(deltalab_register_doc PRIVATE deltalab::core deltalab::warnings)
