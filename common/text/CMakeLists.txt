# "Did you mean" for the "unknown X" errors: edit distance and the known-names hint.
sprung_folder_library(sprung_text LIBS absl::strings)
