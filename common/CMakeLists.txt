# Helpers shared by every library: status macros, the specified PRNG.
sprung_folder_library(sprung_common LIBS absl::status absl::statusor absl::strings)
add_subdirectory(security)
add_subdirectory(text)
add_subdirectory(version)
