# storage: the StudyStore interface; postgres/ (libpq, migrations) and memory/ (unit-test fake);
# testing/ holds the contract test every StudyStore implementation runs.
sprung_folder_library(sprung_storage LIBS sprung_common sprung_text absl::time)
add_subdirectory(testing)
add_subdirectory(postgres)
add_subdirectory(memory)
