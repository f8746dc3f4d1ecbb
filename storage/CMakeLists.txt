# storage: the StudyStore interface; postgres/ (libpq, migrations) and memory/ (unit-test fake).
sprung_folder_library(sprung_storage LIBS sprung_common)
add_subdirectory(postgres)
add_subdirectory(memory)
