# Helpers shared by every library: status macros, field errors, the specified PRNG and the
# fixed-width hex in which checkpoints store bit patterns.
sprung_folder_library(sprung_common LIBS absl::status absl::statusor absl::strings)
add_subdirectory(security)
add_subdirectory(text)
add_subdirectory(version)
