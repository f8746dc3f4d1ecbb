# Header-only helpers shared by every library.
add_library(sprung_common INTERFACE)
target_link_libraries(sprung_common INTERFACE absl::status absl::statusor absl::strings)
